te_add_test(te_tracking_tests
  SOURCES ConventionTest.cpp CameraModelTest.cpp BoardTest.cpp PoseFilterTest.cpp PhotoTest.cpp
          TrackerInputTest.cpp AccuracyTest.cpp
  LIBS thirdeye::tracking thirdeye::input opencv_imgcodecs
  LABELS unit)

# `thirdeye track` end to end: runs the built binary.
if(TARGET thirdeye)
  te_add_test(te_track_command_tests SOURCES TrackCommandTest.cpp
    LIBS nlohmann_json::nlohmann_json LABELS unit)
  add_dependencies(te_track_command_tests thirdeye)
endif()
