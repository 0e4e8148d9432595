te_add_test(te_effects_tests
  SOURCES
    EffectsOptionsTest.cpp PoissonDiskTest.cpp EnvironmentFacesTest.cpp
    SphericalHarmonicsTest.cpp LightEstimatorTest.cpp ParameterPanelTest.cpp
  LIBS thirdeye::effects thirdeye::ui thirdeye::input thirdeye::config opencv_imgproc
  LABELS unit)
