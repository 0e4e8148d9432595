te_add_test(te_benchmark_unit_tests
  SOURCES ReportTest.cpp
  LIBS te_bench_harness nlohmann_json::nlohmann_json)
