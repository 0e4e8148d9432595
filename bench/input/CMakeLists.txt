te_add_executable(bench_input_conversion SOURCES ConversionBench.cpp
  LIBS thirdeye::input opencv_imgproc)
te_add_executable(bench_input_synthetic SOURCES SyntheticBench.cpp LIBS thirdeye::input)

if(THIRDEYE_BUILD_TESTS)
  add_test(NAME bench_input_conversion_quick COMMAND bench_input_conversion --quick)
  add_test(NAME bench_input_synthetic_quick COMMAND bench_input_synthetic --quick)
  set_tests_properties(bench_input_conversion_quick bench_input_synthetic_quick
    PROPERTIES LABELS bench TIMEOUT 300)
endif()
