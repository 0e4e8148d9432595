te_add_test(te_docs_tests SOURCES ConfigurationDocTest.cpp ShippedConfigsTest.cpp LIBS te_demos
  LABELS unit)

# The flags a user runs on those files, through the built programs.
if(TARGET thirdeye AND TARGET thirdeye-demo-hello)
  te_add_test(te_program_flags_tests SOURCES ProgramFlagsTest.cpp LIBS te_demos LABELS unit)
  add_dependencies(te_program_flags_tests thirdeye thirdeye-demo-hello)
  target_compile_definitions(te_program_flags_tests PRIVATE THIRDEYE_CLI="$<TARGET_FILE:thirdeye>"
    THIRDEYE_HELLO="$<TARGET_FILE:thirdeye-demo-hello>")
endif()

# docs/tracking.md's program, run as the page shows on a real photo.
if(TARGET thirdeye-doc-track-image)
  set(_te_photo ${PROJECT_SOURCE_DIR}/../shared/data/photos/singlemarkersoriginal.jpg)
  add_test(NAME docs.tracking_in_code_runs
    COMMAND thirdeye-doc-track-image ${_te_photo})
  set_tests_properties(docs.tracking_in_code_runs PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "marker [0-9]+ at .*\n6 markers\n")
  add_test(NAME docs.tracking_in_code_reports_errors
    COMMAND ${PROJECT_SOURCE_DIR}/tests/e2e/cli/expect-error.sh
            "track-image: error: cannot read image '/nonexistent.jpg'"
            -- $<TARGET_FILE:thirdeye-doc-track-image> /nonexistent.jpg)
  set_tests_properties(docs.tracking_in_code_reports_errors PROPERTIES LABELS unit)
endif()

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

# The API reference (docs/Doxyfile): Doxygen fails on any undocumented public
# name of the modules it lists. Written into the build tree, not the source.
find_program(TE_DOXYGEN doxygen)
if(TE_DOXYGEN)
  add_test(NAME docs.api_reference_complete
    COMMAND sh -c "( cat docs/Doxyfile; echo 'OUTPUT_DIRECTORY = ${CMAKE_CURRENT_BINARY_DIR}/api' ) | \"$0\" -"
            ${TE_DOXYGEN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.api_reference_complete PROPERTIES LABELS unit)
endif()
