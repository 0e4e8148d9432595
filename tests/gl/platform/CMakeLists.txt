te_add_test(te_platform_gl_tests
  SOURCES EglContextTest.cpp
  LIBS te_gl_test_support thirdeye::platform thirdeye::render
  LABELS gl)

# The window test needs an X server: it runs under xvfb-run (package xvfb).
te_add_executable(te_window_check SOURCES WindowCheck.cpp
  LIBS thirdeye::platform thirdeye::render opencv_imgproc)
find_program(TE_XVFB_RUN xvfb-run)
if(TE_XVFB_RUN)
  add_test(NAME gl.window.renders_under_xvfb
    COMMAND ${TE_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:te_window_check>)
else()
  add_test(NAME gl.window.renders_under_xvfb
    COMMAND ${CMAKE_COMMAND} -E echo "skipped: xvfb-run not found (install the xvfb package)")
  set_tests_properties(gl.window.renders_under_xvfb PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()
set_tests_properties(gl.window.renders_under_xvfb PROPERTIES LABELS gl TIMEOUT 120)
