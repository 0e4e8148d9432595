te_add_module(markers
  SOURCES Dictionary.cpp
  PUBLIC_LIBS thirdeye::core opencv_core opencv_aruco)
