# Benchmarks are programs that print figures and ratios against a baseline
# measured in the same run; tests only check that they run. Each module's
# benchmarks live in bench/<module>/.
file(GLOB _te_bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _te_bench_dirs)
foreach(_dir IN LISTS _te_bench_dirs)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
