te_add_test(te_tracking_tests
  SOURCES ConventionTest.cpp
  LIBS thirdeye::tracking
  LABELS unit)
