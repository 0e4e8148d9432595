te_add_module(markers
  SOURCES Dictionary.cpp Board.cpp
    MarkerFamily.cpp    # the one table of ArUco / AprilTag families
  PUBLIC_LIBS thirdeye::core thirdeye::config opencv_core opencv_aruco
  PRIVATE_LIBS PkgConfig::apriltag)
