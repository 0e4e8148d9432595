te_add_test(te_core_tests SOURCES StatsTest.cpp LogTest.cpp LIBS thirdeye::core LABELS unit)
