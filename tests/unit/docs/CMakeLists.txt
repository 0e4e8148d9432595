te_add_test(te_docs_tests SOURCES ConfigurationDocTest.cpp ShippedConfigsTest.cpp LIBS te_demos
  LABELS unit)

# The flags a user runs on those files, through the built programs.
if(TARGET thirdeye AND TARGET thirdeye-demo-hello)
  te_add_test(te_program_flags_tests SOURCES ProgramFlagsTest.cpp LIBS te_demos LABELS unit)
  add_dependencies(te_program_flags_tests thirdeye thirdeye-demo-hello)
  target_compile_definitions(te_program_flags_tests PRIVATE THIRDEYE_CLI="$<TARGET_FILE:thirdeye>"
    THIRDEYE_HELLO="$<TARGET_FILE:thirdeye-demo-hello>")
endif()
