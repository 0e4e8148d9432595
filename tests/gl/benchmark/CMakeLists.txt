# The bench harness and the pipelined loop, on a real headless EGL context.
te_add_test(te_benchmark_gl_tests
  SOURCES PipelineTest.cpp BenchQuickTest.cpp
  LIBS te_bench_harness thirdeye::app nlohmann_json::nlohmann_json
  LABELS gl)
target_compile_definitions(te_benchmark_gl_tests PRIVATE THIRDEYE_CLI="$<TARGET_FILE:thirdeye>")
add_dependencies(te_benchmark_gl_tests thirdeye)

# Its own executable: it replaces the global operator new/delete.
te_add_test(te_allocation_gl_tests
  SOURCES AllocationTest.cpp
  LIBS te_bench_harness thirdeye::app
  LABELS gl)
