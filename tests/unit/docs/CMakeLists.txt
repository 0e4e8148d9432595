te_add_test(te_docs_tests SOURCES ConfigurationDocTest.cpp LIBS te_demos LABELS unit)

# docs/writing-a-tracker.md's example backend, compiled from the page and
# tested against the synthetic ground truth.
set(_te_tracker_doc ${PROJECT_SOURCE_DIR}/docs/writing-a-tracker.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_te_tracker_doc})
file(READ ${_te_tracker_doc} _te_tracker_doc_text)
string(REGEX MATCH "<!-- example: PlainArucoBackend.cpp -->[\r\n]+```cpp[\r\n]+(.*)```[\r\n]+<!-- end example -->"
       _te_m "${_te_tracker_doc_text}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "docs/writing-a-tracker.md: the PlainArucoBackend.cpp example block is missing")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/PlainArucoBackend.cpp CONTENT "${CMAKE_MATCH_1}")
te_add_test(te_doc_tracker_tests
  SOURCES WritingATrackerTest.cpp ${CMAKE_CURRENT_BINARY_DIR}/PlainArucoBackend.cpp
  LIBS thirdeye::tracking thirdeye::input thirdeye::config opencv_aruco
  LABELS unit)
