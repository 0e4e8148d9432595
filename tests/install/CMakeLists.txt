# `make install` works for outsiders: install this build into a scratch
# prefix, then configure and build a tiny consumer project that calls
# find_package(ThirdEye) and links thirdeye::thirdeye, and run it.
add_test(NAME install.consumer_links_against_installed_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-consumer-test.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
          ${CMAKE_CURRENT_BINARY_DIR}/work "${CMAKE_CXX_FLAGS}" ${CMAKE_CXX_COMPILER})
set_tests_properties(install.consumer_links_against_installed_package PROPERTIES
  LABELS install TIMEOUT 600 RUN_SERIAL TRUE)
