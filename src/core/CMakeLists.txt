te_add_module(core
  SOURCES Log.cpp Stats.cpp
  PUBLIC_LIBS Threads::Threads opencv_core)
