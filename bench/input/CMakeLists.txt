te_add_executable(bench_input_conversion SOURCES ConversionBench.cpp
  LIBS thirdeye::input opencv_imgproc)
te_add_executable(bench_input_synthetic SOURCES SyntheticBench.cpp LIBS thirdeye::input)

if(THIRDEYE_BUILD_TESTS)
  # Each case's row with its figures (tests/bench/expect-figures.sh).
  add_test(NAME bench_input_conversion_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^rgba +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+" "^rgb +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+" "^gray +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    -- $<TARGET_FILE:bench_input_conversion> --quick)
  add_test(NAME bench_input_synthetic_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^default \\(noise 2, gradient 0.25\\)( +[0-9]+\\.[0-9]+){7}$" "^no degradations( +[0-9]+\\.[0-9]+){7}$"
    "^all \\(distortion, blur, defocus, jpeg 85\\)( +[0-9]+\\.[0-9]+){7}$" "^sweep, one marker, clean( +[0-9]+\\.[0-9]+){7}$"
    "^default, NV21 output( +[0-9]+\\.[0-9]+){7}$"
    -- $<TARGET_FILE:bench_input_synthetic> --quick)
  set_tests_properties(bench_input_conversion_quick bench_input_synthetic_quick
    PROPERTIES LABELS bench TIMEOUT 300)
endif()
