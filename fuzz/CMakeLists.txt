# libFuzzer targets (clang; the `fuzz` preset compiles everything with
# -fsanitize=fuzzer-no-link,address,undefined). Each target is an executable
# fuzz_<name>; scripts/run-fuzzers runs every one for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "THIRDEYE_BUILD_FUZZERS needs clang (use `cmake --preset fuzz`)")
endif()

# `make fuzz` builds only the target `fuzzers` (not the whole project again with clang).
add_custom_target(fuzzers)

function(te_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  te_set_warnings(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

# Seeds: fuzz/corpus/<name>/ (found by run-fuzzers from the binary's name).
te_add_fuzzer(plf SOURCES PlfFuzzer.cpp LIBS thirdeye::config)
te_add_fuzzer(schema SOURCES SchemaFuzzer.cpp LIBS thirdeye::config)
te_add_fuzzer(gltf SOURCES GltfFuzzer.cpp LIBS thirdeye::render)
te_add_fuzzer(obj SOURCES ObjFuzzer.cpp LIBS thirdeye::render)
te_add_fuzzer(camera SOURCES CameraFuzzer.cpp LIBS thirdeye::core)
te_add_fuzzer(shader SOURCES ShaderFuzzer.cpp LIBS thirdeye::render)
te_add_fuzzer(image SOURCES ImageFuzzer.cpp LIBS thirdeye::core opencv_imgcodecs)
