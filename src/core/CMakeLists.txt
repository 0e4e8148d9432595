te_add_module(core
  SOURCES AtomicFile.cpp Log.cpp Stats.cpp
  PUBLIC_LIBS Threads::Threads opencv_core)
