# The browser build has no `thirdeye` program: its demos are linked by the
# page's program (apps/web) instead.
if(NOT EMSCRIPTEN)
  add_subdirectory(thirdeye)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demos/CMakeLists.txt AND TARGET te_app AND TARGET te_scene)
  add_subdirectory(demos)
endif()
if(EMSCRIPTEN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/web/CMakeLists.txt AND TARGET te_demos)
  add_subdirectory(web)
endif()
