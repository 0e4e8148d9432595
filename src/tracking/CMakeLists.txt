te_add_module(tracking
  SOURCES Pose.cpp PoseFilter.cpp TrackerOptions.cpp
          ArucoBackend.cpp AprilTagBackend.cpp MarkerTracker.cpp
  PUBLIC_LIBS thirdeye::core thirdeye::markers thirdeye::input thirdeye::config
              opencv_aruco opencv_calib3d opencv_imgproc glm::glm
  PRIVATE_LIBS PkgConfig::apriltag)
