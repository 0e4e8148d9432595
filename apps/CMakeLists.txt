add_subdirectory(thirdeye)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demos/CMakeLists.txt)
  add_subdirectory(demos)
endif()
