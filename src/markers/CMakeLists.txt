te_add_module(markers
  SOURCES Dictionary.cpp Board.cpp
  PUBLIC_LIBS thirdeye::core thirdeye::config opencv_core opencv_aruco)
