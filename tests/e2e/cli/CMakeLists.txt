# End-to-end tests of the `thirdeye` command: the AR loop headless and in a
# window (Xvfb), and the errors a user can cause — each a clear message and a
# non-zero exit, checked by text.
set(_te ${CMAKE_CURRENT_SOURCE_DIR})
set(_small --headless --set input.size.width=320 --set input.size.height=240)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)

function(te_e2e name)
  add_test(NAME e2e.${name} COMMAND ${ARGN})
  set_tests_properties(e2e.${name} PROPERTIES LABELS "e2e;gl" TIMEOUT 180
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# Reads back what a run wrote (PNGs decode, videos have their frames).
add_executable(te_check_outputs CheckOutputs.cpp)
target_link_libraries(te_check_outputs PRIVATE opencv_core opencv_imgproc opencv_imgcodecs
  opencv_videoio)
te_set_warnings(te_check_outputs)
set(_check ${_te}/expect-run.sh)
set(_checker $<TARGET_FILE:te_check_outputs>)

# Each checks the exit status (0) as well as the text.
te_e2e(run.help ${_te}/expect-output.sh "--frames.*--headless.*--output"
  -- $<TARGET_FILE:thirdeye> run --help)
te_e2e(info ${_te}/expect-output.sh "renderer: "
  -- $<TARGET_FILE:thirdeye> info)
te_e2e(run.list_demos ${_te}/expect-output.sh "model.*simple"
  -- $<TARGET_FILE:thirdeye> run --list-demos)

# The loop, headless: files written and read back, timings printed.
te_e2e(run.model_headless ${_check} ${_out}/model ${_checker}
  --size 320x240 --images 1 --video-frames 4
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 4
  --output ${_out}/model/demo.mp4 --set output.still=${_out}/model/demo.png)
# `make demo`'s script as the README runs it (fewer, smaller frames).
te_e2e(make_demo_script ${_check} ${_out}/demo ${_checker}
  --size 320x240 --images 1 --video-frames 3
  -- ${CMAKE_COMMAND} -E env DEMO_FRAMES=3 DEMO_OUT=${_out}/demo --unset=DISPLAY --unset=WAYLAND_DISPLAY
  ${PROJECT_SOURCE_DIR}/scripts/demo $<TARGET_FILE:thirdeye>
  --set input.size.width=320 --set input.size.height=240)
te_e2e(run.simple_headless ${_check} ${_out}/simple ${_checker} --size 320x240 --images 2
  -- $<TARGET_FILE:thirdeye> run configs/simple.plf ${_small} --frames 2
  --output ${_out}/simple/frame_%02d.png)
te_e2e(run.hello_example ${_check} ${_out}/hello ${_checker} --size 320x240 --images 1
  -- $<TARGET_FILE:thirdeye-demo-hello> ${_small} --frames 2 --output ${_out}/hello/hello.png)

# A window under Xvfb, its last frame saved and not blank.
find_program(TE_XVFB_RUN xvfb-run)
if(TE_XVFB_RUN)
  te_e2e(run.window_under_xvfb ${_check} ${_out}/window ${_checker} --images 1
    -- ${TE_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
    $<TARGET_FILE:thirdeye> run configs/model.plf --set screen.mode=window
    --set input.size.width=320 --set input.size.height=240 --frames 5
    --output ${_out}/window/window.png)
else()
  te_e2e(run.window_under_xvfb ${CMAKE_COMMAND} -E echo "skipped: xvfb-run not found (package xvfb)")
  set_tests_properties(e2e.run.window_under_xvfb PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

# Errors.
te_e2e(error.shader_does_not_compile ${_te}/expect-error.sh
  "shader 'model.frag' (fragment) does not compile" "model.frag:9:" "9 |     fragColor = vec4(colour, 1.0);"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 1
  --set render.shaderdir=tests/e2e/cli/data/broken-shaders)
te_e2e(error.missing_model ${_te}/expect-error.sh
  "model.file: model 'tests/e2e/cli/data/no-such-bunny.obj': no such file"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 1
  --set model.file=tests/e2e/cli/data/no-such-bunny.obj)
te_e2e(error.malformed_model ${_te}/expect-error.sh
  "malformed.obj': no triangles found"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 1
  --set model.file=tests/e2e/cli/data/malformed.obj)
te_e2e(error.no_egl_display ${_te}/expect-error.sh
  "headless OpenGL: no usable EGL display" "no EGL device 50"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 1
  --set screen.egl.platform=device --set screen.egl.device=50)
te_e2e(error.unwritable_output ${_te}/expect-error.sh
  "output.video: cannot write '/dev/null/out.mp4'"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --frames 1
  --output /dev/null/out.mp4)
te_e2e(error.unknown_demo ${_te}/expect-error.sh
  "unknown demo 'teapot'; known demos:"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --demo teapot)
te_e2e(error.unknown_output_kind ${_te}/expect-error.sh
  "--output 'out.xyz': unknown kind of file"
  -- $<TARGET_FILE:thirdeye> run configs/model.plf ${_small} --output out.xyz)
