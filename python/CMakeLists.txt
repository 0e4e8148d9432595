# The Python module `thirdeye` (docs/python.md): pybind11 over the static
# module libraries, laid out as a package so that the build tree itself is
# importable (PYTHONPATH=<build>/python) and `make install` copies the same
# package into site-packages under the prefix.
#
# The interpreter: the first of Python3_EXECUTABLE (if given), /usr/bin/python3
# (where Debian's python3-numpy installs) and `python3` on PATH that can
# import NumPy. Choose another with -DPython3_EXECUTABLE=/path/to/python3.

if(NOT DEFINED Python3_EXECUTABLE)
  set(_te_candidates /usr/bin/python3)
  find_program(_te_path_python3 NAMES python3 NO_CACHE)
  if(_te_path_python3)
    list(APPEND _te_candidates ${_te_path_python3})
  endif()
  foreach(_py IN LISTS _te_candidates)
    if(EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import numpy" RESULT_VARIABLE _te_rc
        OUTPUT_QUIET ERROR_QUIET)
      if(_te_rc EQUAL 0)
        set(Python3_EXECUTABLE ${_py} CACHE FILEPATH "The Python interpreter of the thirdeye module")
        break()
      endif()
    endif()
  endforeach()
  if(NOT DEFINED Python3_EXECUTABLE)
    message(FATAL_ERROR "THIRDEYE_PYTHON: no Python interpreter with NumPy among "
      "${_te_candidates}; run scripts/install-deps (python3-numpy), pass "
      "-DPython3_EXECUTABLE=/path/to/python3, or -DTHIRDEYE_PYTHON=OFF")
  endif()
endif()

find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  message(FATAL_ERROR "THIRDEYE_PYTHON: ${Python3_EXECUTABLE} lacks its development files "
    "or NumPy; run scripts/install-deps, choose another interpreter with "
    "-DPython3_EXECUTABLE=..., or turn the module off with -DTHIRDEYE_PYTHON=OFF")
endif()
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "THIRDEYE_PYTHON: pybind11 not found; run scripts/install-deps "
    "(pybind11-dev) or turn the module off with -DTHIRDEYE_PYTHON=OFF")
endif()
message(STATUS "thirdeye Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
  "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}); "
  "choose another interpreter with -DPython3_EXECUTABLE=...")

set(_te_pkg ${CMAKE_CURRENT_BINARY_DIR}/thirdeye)

# Few translation units: pybind11 compiles slowly.
pybind11_add_module(te_python MODULE
  src/Module.cpp src/Tracking.cpp src/Sources.cpp)
set_target_properties(te_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${_te_pkg})
target_include_directories(te_python PRIVATE src)
target_link_libraries(te_python PRIVATE
  thirdeye::tracking thirdeye::input thirdeye::config thirdeye::markers thirdeye::calib
  thirdeye::core opencv_core opencv_imgcodecs)
te_set_warnings(te_python)

# The pure-Python part of the package and its stubs, beside the extension.
set(_te_py_files __init__.py __init__.pyi markers.py markers.pyi _core.pyi py.typed)
foreach(_f IN LISTS _te_py_files)
  configure_file(thirdeye/${_f} ${_te_pkg}/${_f} COPYONLY)
endforeach()

# Where `make install` puts the package: the interpreter's platlib under the
# install prefix (e.g. lib/python3.11/site-packages).
if(NOT DEFINED THIRDEYE_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
    OUTPUT_VARIABLE _te_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _te_rc)
  if(NOT _te_rc EQUAL 0 OR NOT _te_site)
    set(_te_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  set(THIRDEYE_PYTHON_INSTALL_DIR ${_te_site} CACHE STRING
    "Where make install puts the thirdeye Python package, relative to the prefix")
endif()
install(TARGETS te_python LIBRARY DESTINATION ${THIRDEYE_PYTHON_INSTALL_DIR}/thirdeye)
list(TRANSFORM _te_py_files PREPEND thirdeye/)
install(FILES ${_te_py_files} DESTINATION ${THIRDEYE_PYTHON_INSTALL_DIR}/thirdeye)

if(THIRDEYE_BUILD_TESTS)
  # The C++ side of the "same results as the C++ tracker" test.
  add_executable(te_python_track_reference tests/track_reference.cpp)
  target_link_libraries(te_python_track_reference PRIVATE
    thirdeye::tracking thirdeye::input thirdeye::config thirdeye::core)
  te_set_warnings(te_python_track_reference)
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};THIRDEYE_TRACK_REFERENCE=$<TARGET_FILE:te_python_track_reference>;THIRDEYE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 900 LABELS python)
endif()
