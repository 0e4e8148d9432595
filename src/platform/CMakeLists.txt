# Windowing and GL contexts: the only module that includes EGL or GLFW headers.
te_add_module(platform
  SOURCES GlContext.cpp EglContext.cpp GlfwWindow.cpp LeakCheck.cpp
  PUBLIC_LIBS thirdeye::core opencv_core
  PRIVATE_LIBS PkgConfig::epoxy glfw ${CMAKE_DL_LIBS})
