te_add_test(te_calib_tests
  SOURCES CalibratorTest.cpp MarkerSheetTest.cpp BoardSheetTest.cpp GridSizeTest.cpp
  LIBS thirdeye::calib thirdeye::markers thirdeye::config opencv_imgcodecs opencv_imgproc
       opencv_calib3d opencv_aruco opencv_videoio PkgConfig::apriltag nlohmann_json::nlohmann_json
  LABELS unit)
# The written camera file must load into the tracker's CameraModel.
if(TARGET te_tracking)
  target_link_libraries(te_calib_tests PRIVATE thirdeye::tracking)
  target_compile_definitions(te_calib_tests PRIVATE TE_HAVE_TRACKING=1)
endif()

# The CLI front: options reach the library, errors reach the user. Each
# checks the exit status as well as the text (tests/e2e/cli's wrappers).
if(TARGET thirdeye)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set(_e2e ${PROJECT_SOURCE_DIR}/tests/e2e/cli)
  file(MAKE_DIRECTORY ${_out})
  add_test(NAME cli.markers.board
    COMMAND ${_e2e}/expect-output.sh
    "wrote .*board.plf.*calibrate with: thirdeye calibrate --pattern charuco --size 5x7 --square 30 --marker 15"
    -- $<TARGET_FILE:thirdeye> markers --board charuco --columns 5 --rows 7 --square 30 --size 15 -o ${_out}/board.pdf)
  add_test(NAME cli.markers.id-out-of-range
    COMMAND ${_e2e}/expect-error.sh
    "thirdeye markers: error: marker id 300 is out of range for DICT_4X4_50"
    -- $<TARGET_FILE:thirdeye> markers --dictionary DICT_4X4_50 --ids 0-3,300 -o ${_out}/bad.pdf)
  add_test(NAME cli.calibrate.no-images
    COMMAND ${_e2e}/expect-error.sh "thirdeye calibrate: error: no images found"
    -- $<TARGET_FILE:thirdeye> calibrate ${_out}/nothing-here/*.jpg -o ${_out}/camera.yml)
  add_test(NAME cli.calibrate.auto-size-charuco
    COMMAND ${_e2e}/expect-error.sh "thirdeye calibrate: error: --size auto finds a chessboard's size only"
    -- $<TARGET_FILE:thirdeye> calibrate --pattern charuco --size auto ${_out} -o ${_out}/camera.yml)
  set_tests_properties(cli.markers.board cli.markers.id-out-of-range cli.calibrate.no-images
    cli.calibrate.auto-size-charuco PROPERTIES LABELS unit)
endif()
