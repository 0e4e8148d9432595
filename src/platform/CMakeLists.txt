# Windowing and GL contexts: the only module that includes EGL, GLFW or
# Emscripten headers. The browser build has WebGL2 through emscripten's
# html5 API (WebGlContext) and the web camera (web/) instead of EGL/GLFW.
if(EMSCRIPTEN)
  te_add_module(platform
    SOURCES GlContext.cpp WebGlContext.cpp
    PUBLIC_LIBS thirdeye::core opencv_core)
else()
  te_add_module(platform
    SOURCES GlContext.cpp EglContext.cpp GlfwWindow.cpp LeakCheck.cpp
    PUBLIC_LIBS thirdeye::core opencv_core
    PRIVATE_LIBS PkgConfig::epoxy glfw ${CMAKE_DL_LIBS})
endif()
