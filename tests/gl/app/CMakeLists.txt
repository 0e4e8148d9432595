te_add_test(te_app_gl_tests
  SOURCES AlignmentTest.cpp AppTest.cpp InputHooksTest.cpp
  LIBS thirdeye::app te_gl_test_support opencv_imgproc opencv_videoio opencv_imgcodecs
  LABELS gl)
