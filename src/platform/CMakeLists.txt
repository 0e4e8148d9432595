# Windowing and GL contexts: the only module that includes EGL or GLFW headers.
if(EMSCRIPTEN)
  # The browser's WebGL2 context and camera (WebGlContext.cpp, web/): no EGL,
  # GLFW or epoxy. Until those sources exist the web build has no platform.
  file(GLOB _te_platform_web CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/WebGlContext.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/web/*.cpp)
  if(_te_platform_web)
    te_add_module(platform SOURCES ${_te_platform_web} PUBLIC_LIBS thirdeye::core opencv_core)
  endif()
  return()
endif()
te_add_module(platform
  SOURCES GlContext.cpp EglContext.cpp GlfwWindow.cpp LeakCheck.cpp
  PUBLIC_LIBS thirdeye::core opencv_core
  PRIVATE_LIBS PkgConfig::epoxy glfw ${CMAKE_DL_LIBS})
