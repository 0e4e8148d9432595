te_add_executable(thirdeye-bench-render SOURCES RenderBench.cpp
  LIBS thirdeye::platform thirdeye::render opencv_imgproc opencv_calib3d)
if(THIRDEYE_BUILD_TESTS)
  # Each section's rows with their figures (tests/bench/expect-figures.sh).
  add_test(NAME bench.render.quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "blit 1:1 .* [0-9]+\\.[0-9]+ ms" "shader, NV21 to RGB, texelFetch +[0-9]+\\.[0-9]+ ms" "undistortion map, texelFetch +[0-9]+\\.[0-9]+ ms"
    "plain glTexSubImage2D, RGBA8 +[0-9]+\\.[0-9]+ ms" "streaming through 2 PBOs, RGBA8 +[0-9]+\\.[0-9]+ ms"
    "Background::upload NV21 \\(Y \\+ UV planes\\) +[0-9]+\\.[0-9]+ ms" "Framebuffer::read -> BGR .* [0-9]+\\.[0-9]+ ms"
    "^ +1 objects, instanced +[0-9]+\\.[0-9]+ ms +[0-9]+\\.[0-9]+ fps" "^ +1000 objects, instanced +[0-9]+\\.[0-9]+ ms +[0-9]+\\.[0-9]+ fps"
    "1000 objects, 1000 separate draws +[0-9]+\\.[0-9]+ ms +[0-9]+\\.[0-9]+ fps"
    -- $<TARGET_FILE:thirdeye-bench-render> --quick)
  set_tests_properties(bench.render.quick PROPERTIES LABELS bench TIMEOUT 300)
endif()
