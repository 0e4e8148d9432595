"""ThirdEye from Python: the marker tracker, synthetic frames with exact
ground truth, the configuration, input sources and camera calibration, on
NumPy arrays (docs/python.md).

    import thirdeye
    src = thirdeye.SyntheticSource(frames=10)
    tracker = thirdeye.Tracker(camera=src.camera)
    for frame in src:
        result = tracker.track(frame.image)
        for m in result.markers:
            truth = frame.truth.marker(m.id)
            print(m.id, abs(m.corners - truth.corners).max())
"""

from ._core import (  # noqa: F401
    BoardPose,
    CalibrationResult,
    CalibrationView,
    Camera,
    CameraSource,
    Config,
    ConfigError,
    Error,
    Frame,
    FrameSource,
    GroundTruth,
    ImageListSource,
    Marker,
    MarkerTruth,
    PoseSolution,
    SyntheticSource,
    Tracker,
    TrackingResult,
    VideoSource,
    calibrate,
    open_source,
)
from . import markers  # noqa: F401

__all__ = [
    "BoardPose", "CalibrationResult", "CalibrationView", "Camera", "CameraSource", "Config",
    "ConfigError", "Error", "Frame", "FrameSource", "GroundTruth", "ImageListSource", "Marker",
    "MarkerTruth", "PoseSolution", "SyntheticSource", "Tracker", "TrackingResult", "VideoSource",
    "calibrate", "open_source", "markers",
]
