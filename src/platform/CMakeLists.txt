# Windowing and GL contexts: the only module that includes EGL, GLFW or
# Emscripten headers. The browser build has WebGL2 through emscripten's
# html5 API (WebGlContext), the page bridge and the web camera (web/)
# instead of EGL/GLFW.
if(EMSCRIPTEN)
  te_add_module(platform
    SOURCES GlContext.cpp WebGlContext.cpp web/WebPage.cpp web/WebCamera.cpp
    PUBLIC_LIBS thirdeye::core thirdeye::input opencv_core)
  # The camera's JavaScript half, for whatever links the platform.
  target_link_options(te_platform INTERFACE
    "SHELL:--js-library ${CMAKE_CURRENT_SOURCE_DIR}/web/camera.js")
  set_property(TARGET te_platform APPEND PROPERTY INTERFACE_LINK_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/web/camera.js)
else()
  te_add_module(platform
    SOURCES GlContext.cpp EglContext.cpp GlfwWindow.cpp LeakCheck.cpp
    PUBLIC_LIBS thirdeye::core opencv_core
    PRIVATE_LIBS PkgConfig::epoxy glfw ${CMAKE_DL_LIBS})
endif()
