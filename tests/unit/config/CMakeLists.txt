te_add_test(te_config_tests
  SOURCES ThesisExamplesTest.cpp ParameterListTest.cpp ValueTest.cpp RoundTripTest.cpp
          SyntaxErrorTest.cpp GetErrorTest.cpp SchemaTest.cpp LoadConfigurationTest.cpp
          BinderTest.cpp NumberTextTest.cpp
  LIBS thirdeye::config
  LABELS unit)

# `thirdeye config` end to end: runs the built CLI.
if(TARGET thirdeye)
  te_add_test(te_config_cli_tests SOURCES ConfigCommandTest.cpp LIBS te_demos LABELS unit)
  add_dependencies(te_config_cli_tests thirdeye)
  target_compile_definitions(te_config_cli_tests PRIVATE THIRDEYE_CLI="$<TARGET_FILE:thirdeye>")
endif()
