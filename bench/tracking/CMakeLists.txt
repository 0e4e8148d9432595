te_add_executable(bench_tracking_speed SOURCES SpeedBench.cpp
  LIBS thirdeye::tracking thirdeye::input)
te_add_executable(bench_tracking_accuracy SOURCES AccuracyBench.cpp
  LIBS thirdeye::tracking thirdeye::input)

if(THIRDEYE_BUILD_TESTS)
  add_test(NAME bench_tracking_speed_quick COMMAND bench_tracking_speed --quick)
  add_test(NAME bench_tracking_accuracy_quick COMMAND bench_tracking_accuracy --quick)
  set_tests_properties(bench_tracking_speed_quick bench_tracking_accuracy_quick
    PROPERTIES LABELS bench TIMEOUT 300)
endif()
