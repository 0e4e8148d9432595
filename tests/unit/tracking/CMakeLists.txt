te_add_test(te_tracking_tests
  SOURCES ConventionTest.cpp CameraModelTest.cpp BoardTest.cpp PoseFilterTest.cpp PhotoTest.cpp
          TrackerInputTest.cpp AccuracyTest.cpp
  LIBS thirdeye::tracking thirdeye::input opencv_imgcodecs
  LABELS unit)
