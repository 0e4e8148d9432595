te_add_test(te_docs_tests SOURCES ConfigurationDocTest.cpp LIBS te_demos LABELS unit)
