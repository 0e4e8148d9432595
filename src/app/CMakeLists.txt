te_add_module(app
  SOURCES Parameters.cpp
  PUBLIC_LIBS thirdeye::config)
