# Built on the harness of `thirdeye bench` (apps/thirdeye/bench): the
# settings, sequences and the OpenCV baseline are its TrackingCommon.hpp.
te_add_executable(bench_tracking_speed SOURCES SpeedBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input)
te_add_executable(bench_tracking_accuracy SOURCES AccuracyBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input)
te_add_executable(bench_tracking_phase SOURCES PhaseSweepBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input opencv_imgcodecs)
te_add_executable(bench_tracking_moving SOURCES MovingSweepBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input opencv_imgcodecs)

if(THIRDEYE_BUILD_TESTS)
  # Each sequence and setting with its figures (tests/bench/expect-figures.sh).
  add_test(NAME bench_tracking_speed_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^sweep \\(still images\\): 4 frames" "^orbit \\(video\\): 4 frames" "^sweep, tag36h11 codes: 4 frames"
    "^OpenCV detectMarkers, default parameters \\(baseline\\) +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    "^ThirdEye default \\(aruco, .* +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    "^ThirdEye video fast path \\(default \\+ tracker.video.enabled\\) +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    "^AprilTag default \\(apriltag backend, detector auto = fast\\) +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    "^AprilTag 3 decimate 1 +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+ +[0-9]+\\.[0-9]+"
    "AprilTag default \\(fast\\) against OpenCV's default on tag36h11: [0-9]+\\.[0-9]+x cpu"
    "default still-image setting on the sweep: [0-9]+\\.[0-9]+x cpu" "video fast path on the orbit: [0-9]+\\.[0-9]+x cpu"
    -- $<TARGET_FILE:bench_tracking_speed> --quick)
  add_test(NAME bench_tracking_accuracy_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^aruco default \\(ArUco3, edges\\) +[0-9]+/[0-9]+ +0( +[0-9]+\\.[0-9]+){7}$"
    "^aruco fast=false, apriltag refinement +[0-9]+/[0-9]+ +0( +[0-9]+\\.[0-9]+){7}$"
    "^apriltag default \\(detector fast\\) +[0-9]+/[0-9]+ +0( +[0-9]+\\.[0-9]+){7}$"
    "^apriltag3 \\(decimate 2\\) +[0-9]+/[0-9]+ +0( +[0-9]+\\.[0-9]+){7}$"
    "^apriltag3 decimate 4 +[0-9]+/[0-9]+ +0( +[0-9]+\\.[0-9]+){7}$"
    -- $<TARGET_FILE:bench_tracking_accuracy> --quick)
  add_test(NAME bench_tracking_phase_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^DICT_4X4_50 total: [0-9]+ markers; ThirdEye default: [0-9]+ missed"
    "^markers OpenCV's default finds and ThirdEye's default misses: [0-9]+"
    -- $<TARGET_FILE:bench_tracking_phase> --quick)
  # A bad --size: exit status 2 and a message naming the option and the form.
  add_test(NAME bench_tracking_phase_bad_size
    COMMAND bash -c "out=$(\"$0\" --size 12x5 2>&1); rc=$?; echo \"$out\"; [[ $rc -eq 2 ]] && grep -q -- \"--size: '12x5' is not WIDTHxHEIGHT\" <<<\"$out\""
            $<TARGET_FILE:bench_tracking_phase>)
  add_test(NAME bench_tracking_moving_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^fast motion / clean +[0-9]+ +[0-9]+ +[0-9]+ \\|"
    "^fullsearchinterval 10: [0-9]+ missed while tracked, [0-9]+ new or lost \\(of them [0-9]+ seen in the last 10 frames and [0-9]+ in frames searched whole: both must be 0\\), longest run [0-9]+ frames"
    -- $<TARGET_FILE:bench_tracking_moving> --quick)
  set_tests_properties(bench_tracking_speed_quick bench_tracking_accuracy_quick bench_tracking_phase_quick
    bench_tracking_phase_bad_size bench_tracking_moving_quick
    PROPERTIES LABELS bench TIMEOUT 300)
endif()

# Decision margins of true markers and false ids: the data behind the
# mindecisionmargin defaults (docs/tracking.md).
te_add_executable(bench_tracking_margin SOURCES MarginBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input opencv_imgcodecs)
target_compile_definitions(bench_tracking_margin PRIVATE
  THIRDEYE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
if(THIRDEYE_BUILD_TESTS)
  add_test(NAME bench_tracking_margin_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^DICT_4X4_50 +true +[0-9]+: min +-?[0-9]+\\.[0-9]+ .* default [0-9.]+: true lost 0, false kept 0"
    "^tag16h5 +true +[0-9]+: min +-?[0-9]+\\.[0-9]+ .* default [0-9.]+: true lost 0, false kept 0"
    -- $<TARGET_FILE:bench_tracking_margin> --quick)
  set_tests_properties(bench_tracking_margin_quick PROPERTIES LABELS bench TIMEOUT 300)
endif()

# The apriltag backend's fast detector against AprilTag 3, case by case.
te_add_executable(bench_tracking_apriltag SOURCES AprilTagSweepBench.cpp
  LIBS te_bench_harness thirdeye::tracking thirdeye::input opencv_imgcodecs)
if(THIRDEYE_BUILD_TESTS)
  add_test(NAME bench_tracking_apriltag_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/expect-figures.sh
    "^phase sweep: markers AprilTag 3 at decimate 1 finds and the fast default misses: [0-9]+"
    "^accuracy sweep: markers AprilTag 3 at decimate 1 finds and the fast default misses: [0-9]+"
    -- $<TARGET_FILE:bench_tracking_apriltag> --quick)
  set_tests_properties(bench_tracking_apriltag_quick PROPERTIES LABELS bench TIMEOUT 300)
endif()
