te_add_test(te_input_tests
  SOURCES
    SyntheticSceneTest.cpp
  LIBS thirdeye::input thirdeye::markers opencv_imgproc opencv_imgcodecs opencv_videoio opencv_aruco
    opencv_calib3d
  LABELS unit)
