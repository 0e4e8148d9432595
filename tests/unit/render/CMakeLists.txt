# GL-free parts of render/: the shader preprocessor (ShaderSource).
te_add_test(te_render_unit_tests SOURCES ShaderSourceTest.cpp LIBS thirdeye::render LABELS unit)
