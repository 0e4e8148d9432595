# Hostile input (issue 14): one test per class of bad or malicious input —
# bombs, files outside their folder, lost outputs, unclear messages. Each
# checks the exit code or exception, the message text, that a canary file
# outside the test's folder never shows up, and that no output is lost.
# In-process where a loader can be called directly; through the `thirdeye`
# binary for the command-line classes. Seconds in all.
te_add_test(te_hostile_tests SOURCES HostileTest.cpp
  LIBS thirdeye::render thirdeye::input thirdeye::core thirdeye::config opencv_imgcodecs
  LABELS "unit;hostile")
if(TARGET thirdeye)
  add_dependencies(te_hostile_tests thirdeye)
  target_compile_definitions(te_hostile_tests PRIVATE THIRDEYE_CLI="$<TARGET_FILE:thirdeye>")
endif()
