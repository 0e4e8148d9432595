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
    COMMAND thirdeye-doc-track-image /nonexistent.jpg)
  set_tests_properties(docs.tracking_in_code_reports_errors PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "track-image: error: cannot read image '/nonexistent.jpg'\n$")
endif()
