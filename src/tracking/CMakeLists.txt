# Detector backends: te_detector_backend(<name> <sources>...) adds a
# backend's sources and lists te::<name>DetectorBackend() in the registry
# (DetectorRegistry.hpp), in this order: tracker.backend's allowed values.
# A new backend is its own files plus one line here.
set(_te_backend_sources "")
set(_te_backend_list "")
macro(te_detector_backend name)
  list(APPEND _te_backend_sources ${ARGN})
  string(APPEND _te_backend_list "TE_DETECTOR_BACKEND(${name})\n")
endmacro()

te_detector_backend(aruco ArucoBackend.cpp CodeMargin.cpp SearchResize.cpp)
te_detector_backend(apriltag AprilTagBackend.cpp AprilTagFastDetector.cpp)

file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/DetectorBackends.inc CONTENT "${_te_backend_list}")

te_add_module(tracking
  SOURCES Pose.cpp PoseFilter.cpp TrackerOptions.cpp DetectorRegistry.cpp
          MarkerTracker.cpp VideoSearch.cpp BoardEstimation.cpp DictionaryProbe.cpp ${_te_backend_sources}
  PUBLIC_LIBS thirdeye::core thirdeye::markers thirdeye::input thirdeye::config
              opencv_aruco opencv_calib3d opencv_imgproc glm::glm
  PRIVATE_LIBS PkgConfig::apriltag)
target_include_directories(te_tracking PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
