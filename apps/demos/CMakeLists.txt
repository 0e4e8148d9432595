# Demos: apps/demos/<name>/<name>.cpp, each defining te::demos::<name>Demo().
# They are linked into `thirdeye` (thirdeye run picks one by its `demo` key).
file(GLOB _te_demo_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _te_demo_dirs)
set(_te_demo_sources "")
set(_te_demo_list "")
foreach(_dir IN LISTS _te_demo_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/${_name}.cpp)
    list(APPEND _te_demo_sources ${_dir}/${_name}.cpp)
    string(APPEND _te_demo_list "TE_DEMO(${_name})\n")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/Demos.inc CONTENT "${_te_demo_list}")

add_library(te_demos STATIC Demos.cpp ${_te_demo_sources})
target_include_directories(te_demos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(te_demos PUBLIC thirdeye::app PRIVATE opencv_imgproc)
target_link_libraries(te_demos PRIVATE thirdeye::scene thirdeye::effects opencv_calib3d)
te_set_warnings(te_demos)
# demos::findConfig(): `thirdeye run model` from the build tree too.
target_compile_definitions(te_demos PRIVATE THIRDEYE_SOURCE_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
# `thirdeye run` (apps/thirdeye/CmdRun.cpp) needs the registry.
if(TARGET thirdeye)
  target_link_libraries(thirdeye PRIVATE te_demos)
endif()
# The documents' example programs are desktop programs.
if(EMSCRIPTEN)
  return()
endif()

# docs/writing-a-demo.md's complete example is compiled from the document
# itself, so the text a newcomer copies cannot rot.
set(_te_doc ${PROJECT_SOURCE_DIR}/docs/writing-a-demo.md)
if(EXISTS ${_te_doc})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_te_doc})
  file(READ ${_te_doc} _te_doc_text)
  string(REGEX MATCH "<!-- example: hello.cpp -->[\r\n]+```cpp[\r\n]+(.*)```[\r\n]+<!-- end example -->" _m "${_te_doc_text}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "docs/writing-a-demo.md: the hello.cpp example block is missing")
  endif()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hello.cpp CONTENT "${CMAKE_MATCH_1}")
  te_add_executable(thirdeye-demo-hello SOURCES ${CMAKE_CURRENT_BINARY_DIR}/hello.cpp
    LIBS thirdeye::thirdeye)
endif()

# docs/tracking.md's "In code" program, compiled from the page the same way;
# it links only the tracking component, as the page says.
set(_te_doc ${PROJECT_SOURCE_DIR}/docs/tracking.md)
if(EXISTS ${_te_doc})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_te_doc})
  file(READ ${_te_doc} _te_doc_text)
  string(REGEX MATCH "<!-- example: track-image.cpp -->[\r\n]+```cpp[\r\n]+(.*)```[\r\n]+<!-- end example -->" _m "${_te_doc_text}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "docs/tracking.md: the track-image.cpp example block is missing")
  endif()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/track-image.cpp CONTENT "${CMAKE_MATCH_1}")
  te_add_executable(thirdeye-doc-track-image SOURCES ${CMAKE_CURRENT_BINARY_DIR}/track-image.cpp
    LIBS thirdeye::tracking opencv_imgcodecs)
endif()
