# Typed stubs of the thirdeye package: everything comes from thirdeye._core.
from ._core import (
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
from . import markers

__all__ = [
    "BoardPose", "CalibrationResult", "CalibrationView", "Camera", "CameraSource", "Config",
    "ConfigError", "Error", "Frame", "FrameSource", "GroundTruth", "ImageListSource", "Marker",
    "MarkerTruth", "PoseSolution", "SyntheticSource", "Tracker", "TrackingResult", "VideoSource",
    "calibrate", "open_source", "markers",
]
