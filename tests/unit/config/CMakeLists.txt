te_add_test(te_config_tests
  SOURCES ThesisExamplesTest.cpp ParameterListTest.cpp ValueTest.cpp RoundTripTest.cpp
          SyntaxErrorTest.cpp GetErrorTest.cpp SchemaTest.cpp LoadConfigurationTest.cpp
  LIBS thirdeye::config
  LABELS unit)
