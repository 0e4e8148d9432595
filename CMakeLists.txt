cmake_minimum_required(VERSION 3.25)
project(ThirdEye VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(THIRDEYE_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(THIRDEYE_BUILD_TESTS "Build the tests" ON)
option(THIRDEYE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(THIRDEYE_BUILD_APPS "Build the thirdeye program and the demos" ON)
option(BUILD_SHARED_LIBS "Build the modules as shared libraries (default: static)" OFF)
# The browser build (emcc; CMakePresets web-simd-mt, web-plain; cmake/ThirdEyeWeb.cmake):
# the framework, the tracker, the demos and the portable unit tests, run
# under node. No Python module, fuzzers, native benchmarks, `thirdeye`
# program or install tests there.
if(EMSCRIPTEN)
  set(THIRDEYE_PYTHON OFF CACHE BOOL "" FORCE)
  set(THIRDEYE_BUILD_FUZZERS OFF CACHE BOOL "" FORCE)
  set(THIRDEYE_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
  set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# Before any module: te_add_module() writes CMAKE_INSTALL_INCLUDEDIR into the
# exported include path, and it is empty until GNUInstallDirs defines it.
include(GNUInstallDirs)
if(BUILD_SHARED_LIBS)
  # Installed programs find the libraries beside them, wherever the prefix is.
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
include(ThirdEyeDependencies)
include(ThirdEyeModule)
# <thirdeye/core/Version.hpp>: THIRDEYE_VERSION_* from project(VERSION).
configure_file(cmake/Version.hpp.in ${PROJECT_BINARY_DIR}/include/thirdeye/core/Version.hpp @ONLY)

# Every module lives in src/<module>/ with its own CMakeLists.txt calling
# te_add_module(); adding a module is adding a folder.
file(GLOB _te_module_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/src/*)
list(SORT _te_module_dirs)
# Without its platform (the web sources not written yet) the browser build
# stops below ui, app and scene.
set(_te_skip_modules "")
if(EMSCRIPTEN)
  file(GLOB _te_web_platform ${PROJECT_SOURCE_DIR}/src/platform/WebGlContext.cpp
       ${PROJECT_SOURCE_DIR}/src/platform/web/*.cpp)
  if(NOT _te_web_platform)
    set(_te_skip_modules platform ui app scene)
    message(STATUS "ThirdEye web: no src/platform/WebGlContext.cpp yet: building without "
                   "${_te_skip_modules}")
  endif()
endif()
foreach(_dir IN LISTS _te_module_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(EXISTS ${_dir}/CMakeLists.txt AND NOT _name IN_LIST _te_skip_modules)
    add_subdirectory(${_dir})
  endif()
endforeach()

if(EXISTS ${PROJECT_SOURCE_DIR}/shaders/CMakeLists.txt)
  add_subdirectory(shaders)
endif()
te_finish_modules()  # umbrella thirdeye::thirdeye

if(THIRDEYE_BUILD_APPS AND EXISTS ${PROJECT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()

if(THIRDEYE_BUILD_TESTS)
  include(CTest)
  enable_testing()
  add_subdirectory(tests)
endif()

option(THIRDEYE_BUILD_BENCHMARKS "Build the benchmark programs" ON)
if(THIRDEYE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Python module (python/, docs/python.md); needs pybind11-dev and python3-numpy.
option(THIRDEYE_PYTHON "Build the Python module thirdeye" ON)
if(THIRDEYE_PYTHON)
  add_subdirectory(python)
endif()

if(THIRDEYE_BUILD_FUZZERS AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

if(NOT EMSCRIPTEN)
  include(ThirdEyeInstall)
endif()
