te_add_test(te_core_tests SOURCES StatsTest.cpp LogTest.cpp AtomicFileTest.cpp EnumNamesTest.cpp LIBS thirdeye::core LABELS unit)
