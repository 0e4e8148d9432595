te_add_test(te_render_gl_tests
  SOURCES ShaderTest.cpp BackgroundTest.cpp FramebufferTest.cpp SceneTest.cpp
  LIBS te_gl_test_support thirdeye::render thirdeye::platform opencv_imgproc opencv_calib3d
  LABELS gl)
# Geometry and file loading need no GL context.
te_add_test(te_render_tests
  SOURCES MeshDataTest.cpp ModelDataTest.cpp
  LIBS thirdeye::render
  LABELS unit)
