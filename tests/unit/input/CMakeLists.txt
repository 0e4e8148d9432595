# SourceTest reads and writes video files (videoio): not in the browser build.
set(_te_source_test SourceTest.cpp)
if(EMSCRIPTEN)
  set(_te_source_test "")
endif()
te_add_test(te_input_tests
  SOURCES
    ConversionTest.cpp
    InputOptionsTest.cpp
    ${_te_source_test}
    SyntheticSceneTest.cpp
    SyntheticFrameHashTest.cpp
  LIBS thirdeye::input thirdeye::config thirdeye::markers opencv_imgproc opencv_imgcodecs ${TE_OPENCV_VIDEOIO} opencv_aruco
    opencv_calib3d
  LABELS unit)
