# The browser build's GTest:: targets come with THIRDEYE_WEB_DEPS.
if(NOT EMSCRIPTEN)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Helpers every test may use (shared-data lookup, image comparison, ...).
add_library(te_test_support STATIC support/SharedData.cpp support/RunCommand.cpp)
target_include_directories(te_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(te_test_support PUBLIC GTest::gtest)
target_compile_definitions(te_test_support PRIVATE
  THIRDEYE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
te_set_warnings(te_test_support)

# te_add_test(<name> SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable; each TEST becomes its own CTest test.
function(te_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} te_test_support GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE THIRDEYE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    THIRDEYE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  te_set_warnings(${name})
  if(EMSCRIPTEN)
    # Run by node (the CROSSCOMPILING_EMULATOR, see CMakePresets.json), reading
    # the real file system (NODERAWFS), so ../shared/data and the repository
    # have the same paths as on the desktop. main() on a pthread (simd-mt), so
    # that joining the threads it starts never waits on the thread that would
    # have to create their workers. One CTest test per program: each node
    # start compiles the whole module again.
    target_link_options(${name} PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sINITIAL_MEMORY=268435456)
    if(THIRDEYE_WEB_VARIANT STREQUAL "simd-mt")
      target_link_options(${name} PRIVATE -sPROXY_TO_PTHREAD=1)
    endif()
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS};web" TIMEOUT 1500)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The browser build runs the unit tests of the portable modules under node:
# the same sources, those of them that need no GL context, video file, camera
# or `thirdeye` program (the folders' CMakeLists.txt leave those out).
if(EMSCRIPTEN)
  foreach(_dir config core tracking input)
    add_subdirectory(unit/${_dir})
  endforeach()
  return()
endif()

add_subdirectory(install)

# tests/unit/<module>, tests/gl/<module>, tests/e2e/<topic>: each folder with a CMakeLists.txt.
file(GLOB _te_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/gl/* ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*)
list(SORT _te_test_dirs)
foreach(_dir IN LISTS _te_test_dirs)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
add_subdirectory(hostile) # bad and malicious inputs (issue 14)
# The browser build's end-to-end tests in headless Chromium (tests/web):
# registered when the site exists at configure time (out/web/index.html,
# from `make web`) or when asked for with THIRDEYE_WEB_TESTS=ON.
option(THIRDEYE_WEB_TESTS "Register the headless-Chromium tests of out/web even before it is built" OFF)
if(NOT EMSCRIPTEN AND (THIRDEYE_WEB_TESTS OR EXISTS ${PROJECT_SOURCE_DIR}/out/web/index.html))
  add_subdirectory(web)
endif()
