# The effects on a headless EGL context (llvmpipe in CI, also under ASan):
# few, small renders (200x150), shadow maps of 1024-2048.
te_add_test(te_effects_gl_tests
  SOURCES EffectsScene.cpp ShadowTest.cpp RefractionTest.cpp LightTest.cpp TuningPanelTest.cpp
  LIBS te_gl_test_support thirdeye::effects thirdeye::ui thirdeye::render thirdeye::tracking
       thirdeye::platform opencv_imgproc
  LABELS gl)

# The effects demos run through the registry (configs/*.plf, headless).
te_add_test(te_effects_demo_tests
  SOURCES DemoTest.cpp
  LIBS te_demos te_gl_test_support thirdeye::app opencv_imgproc opencv_imgcodecs opencv_calib3d
  LABELS gl)
