te_add_executable(thirdeye-bench-render SOURCES RenderBench.cpp
  LIBS thirdeye::platform thirdeye::render opencv_imgproc opencv_calib3d)
if(THIRDEYE_BUILD_TESTS)
  add_test(NAME bench.render.quick COMMAND thirdeye-bench-render --quick)
  set_tests_properties(bench.render.quick PROPERTIES LABELS bench TIMEOUT 300)
endif()
