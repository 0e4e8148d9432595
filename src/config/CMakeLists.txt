te_add_module(config
  SOURCES Value.cpp Lexer.cpp Parser.cpp ParameterList.cpp Schema.cpp
  PUBLIC_LIBS thirdeye::core)
