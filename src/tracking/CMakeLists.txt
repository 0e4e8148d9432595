te_add_module(tracking
  SOURCES Dictionary.cpp
  PUBLIC_LIBS thirdeye::core opencv_core opencv_aruco opencv_calib3d glm::glm
  PRIVATE_LIBS PkgConfig::apriltag)
