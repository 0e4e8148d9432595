te_add_test(te_calib_tests
  SOURCES CalibratorTest.cpp MarkerSheetTest.cpp BoardSheetTest.cpp GridSizeTest.cpp
  LIBS thirdeye::calib thirdeye::markers thirdeye::config opencv_imgcodecs opencv_imgproc
       opencv_calib3d opencv_aruco opencv_videoio PkgConfig::apriltag
  LABELS unit)
# The written camera file must load into the tracker's CameraModel.
if(TARGET te_tracking)
  target_link_libraries(te_calib_tests PRIVATE thirdeye::tracking)
  target_compile_definitions(te_calib_tests PRIVATE TE_HAVE_TRACKING=1)
endif()

# The CLI front: options reach the library, errors reach the user.
if(TARGET thirdeye)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(MAKE_DIRECTORY ${_out})
  add_test(NAME cli.markers.board
    COMMAND thirdeye markers --board charuco --columns 5 --rows 7 --square 30 --size 15 -o ${_out}/board.pdf)
  set_tests_properties(cli.markers.board PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "wrote .*board.plf.*calibrate with: thirdeye calibrate --pattern charuco --size 5x7 --square 30 --marker 15")
  add_test(NAME cli.markers.id-out-of-range
    COMMAND thirdeye markers --dictionary DICT_4X4_50 --ids 0-3,300 -o ${_out}/bad.pdf)
  set_tests_properties(cli.markers.id-out-of-range PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "thirdeye markers: error: marker id 300 is out of range for DICT_4X4_50")
  add_test(NAME cli.calibrate.no-images
    COMMAND thirdeye calibrate ${_out}/nothing-here/*.jpg -o ${_out}/camera.yml)
  set_tests_properties(cli.calibrate.no-images PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "thirdeye calibrate: error: no images found")
endif()
if(TARGET thirdeye)
  add_test(NAME cli.calibrate.auto-size-charuco
    COMMAND thirdeye calibrate --pattern charuco --size auto ${CMAKE_CURRENT_BINARY_DIR}/cli -o ${CMAKE_CURRENT_BINARY_DIR}/cli/camera.yml)
  set_tests_properties(cli.calibrate.auto-size-charuco PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "thirdeye calibrate: error: --size auto finds a chessboard's size only")
endif()
