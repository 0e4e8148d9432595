# The benchmark harness of `thirdeye bench` (docs/benchmarks.md): the bench
# app and scene, the runner for the three cases, colour-conversion and
# tracking comparisons, and the JSON / Markdown / SVG reports. It sits beside
# the command that uses it and is not part of the installed library (nor of
# thirdeye::thirdeye); the programs in bench/ link it too.

# The revision is baked in when CMake configures ("unknown" outside a git
# checkout); reconfigure to refresh it.
set(_te_git_revision "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _te_rev
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _te_rev_rc)
  if(_te_rev_rc EQUAL 0 AND _te_rev)
    set(_te_git_revision ${_te_rev})
  endif()
endif()

add_library(te_bench_harness STATIC
  BenchApp.cpp BenchRunner.cpp ConversionBench.cpp TrackingBench.cpp SystemInfo.cpp
  Report.cpp Charts.cpp ReportFiles.cpp Progress.cpp)
target_include_directories(te_bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..) # <bench/...>
target_link_libraries(te_bench_harness
  PUBLIC thirdeye::app thirdeye::effects thirdeye::core nlohmann_json::nlohmann_json opencv_core
  PRIVATE thirdeye::tracking thirdeye::input thirdeye::markers thirdeye::platform
          opencv_imgproc opencv_aruco opencv_calib3d)
te_set_warnings(te_bench_harness)
set_source_files_properties(SystemInfo.cpp PROPERTIES COMPILE_DEFINITIONS
  "THIRDEYE_GIT_REVISION=\"${_te_git_revision}\";THIRDEYE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
