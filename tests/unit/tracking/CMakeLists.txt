te_add_test(te_tracking_tests
  SOURCES ConventionTest.cpp CameraModelTest.cpp BoardTest.cpp PoseFilterTest.cpp PhotoTest.cpp
          TrackerInputTest.cpp AccuracyTest.cpp DictionaryProbeTest.cpp SearchGridTest.cpp
          SearchResizeTest.cpp
  LIBS thirdeye::tracking thirdeye::input opencv_imgcodecs
  LABELS unit)
# SearchGridTest and SearchResizeTest check internals of the aruco backend
# (the fast search's frame width and its downscale, src/tracking).
target_include_directories(te_tracking_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/tracking)

# `thirdeye track` end to end: runs the built binary.
if(TARGET thirdeye)
  te_add_test(te_track_command_tests SOURCES TrackCommandTest.cpp
    LIBS nlohmann_json::nlohmann_json LABELS unit)
  add_dependencies(te_track_command_tests thirdeye)
endif()

# Recall and false ids on sweeps that cannot be tuned to (issue 12); the
# renderer is the phase benchmark's (bench/tracking/PhaseSweep.hpp).
te_add_test(te_tracking_sweep_tests
  SOURCES PhaseSweepTest.cpp FalsePositiveTest.cpp AprilTagFastTest.cpp
  LIBS thirdeye::tracking thirdeye::input opencv_imgcodecs
  LABELS unit)
target_include_directories(te_tracking_sweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/tracking)

# The video fast path against a full search on a moving sweep (issue 12);
# the renderer is the moving benchmark's (bench/tracking/MovingSweep.hpp).
te_add_test(te_tracking_video_tests
  SOURCES VideoParityTest.cpp
  LIBS thirdeye::tracking thirdeye::input opencv_imgcodecs
  LABELS unit)
target_include_directories(te_tracking_video_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/tracking)
