te_add_test(te_benchmark_unit_tests
  SOURCES ReportTest.cpp
  LIBS thirdeye::benchmark nlohmann_json::nlohmann_json)
