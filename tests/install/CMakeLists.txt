# `make install` works for outsiders: install this build into a scratch
# prefix, then build small consumer projects against it (the whole package,
# the tracking component alone, pkg-config) and run them; and the same with
# shared libraries (a libraries-only build, BUILD_SHARED_LIBS=ON).
add_test(NAME install.consumer_links_against_installed_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-consumer-test.sh static ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/static
          "${CMAKE_CXX_FLAGS}" ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
set_tests_properties(install.consumer_links_against_installed_package PROPERTIES
  LABELS install TIMEOUT 600 RUN_SERIAL TRUE)
# The shared build compiles the libraries again (a compiler cache makes it
# cheap): only in the plain release build, not under the sanitizers.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize" AND NOT BUILD_SHARED_LIBS)
  add_test(NAME install.shared_libraries_and_pkg_config
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-consumer-test.sh shared ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/shared
            "${CMAKE_CXX_FLAGS}" ${CMAKE_CXX_COMPILER} ${PROJECT_VERSION})
  set_tests_properties(install.shared_libraries_and_pkg_config PROPERTIES
    LABELS install TIMEOUT 1200 RUN_SERIAL TRUE)
endif()
