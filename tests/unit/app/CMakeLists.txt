# The sinks that need no GL context (the .y4m writer).
te_add_test(te_app_tests SOURCES Y4mSinkTest.cpp LIBS thirdeye::app opencv_videoio LABELS unit)
