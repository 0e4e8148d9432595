te_add_test(te_input_tests
  SOURCES
    ConversionTest.cpp
    InputOptionsTest.cpp
    SourceTest.cpp
    SyntheticSceneTest.cpp
    SyntheticFrameHashTest.cpp
  LIBS thirdeye::input thirdeye::config thirdeye::markers opencv_imgproc opencv_imgcodecs opencv_videoio opencv_aruco
    opencv_calib3d
  LABELS unit)
