"""Every mistake a user can make from Python is a Python exception with a
message that says what is wrong — never a crash."""

import numpy as np
import pytest

import thirdeye


@pytest.fixture(scope="module")
def tracker():
    return thirdeye.Tracker()


def test_bad_dtype(tracker):
    with pytest.raises(TypeError, match="dtype uint8, not float32"):
        tracker.track(np.zeros((48, 64), np.float32))
    with pytest.raises(TypeError, match="dtype uint8, not uint16"):
        tracker.track(np.zeros((48, 64), np.uint16))


def test_not_an_array(tracker):
    with pytest.raises(TypeError, match="numpy.ndarray or a thirdeye.Frame, not list"):
        tracker.track([[0, 0], [0, 0]])


def test_wrong_shapes(tracker):
    with pytest.raises(ValueError, match=r"cannot tell the pixel format of an array of shape \(48, 64, 5\)"):
        tracker.track(np.zeros((48, 64, 5), np.uint8))
    with pytest.raises(ValueError, match="1 to 4 channels"):
        tracker.track(np.zeros((48, 64, 5), np.uint8), format="bgr")
    with pytest.raises(ValueError, match="cannot tell the pixel format"):
        tracker.track(np.zeros((48, 64, 2), np.uint8))
    with pytest.raises(ValueError, match="format bgr needs a uint8 array of shape 48x64x3, not 48x64"):
        tracker.track(np.zeros((48, 64), np.uint8), format="bgr")
    with pytest.raises(ValueError, match="1, 2 or 3 dimensions, not 4"):
        tracker.track(np.zeros((2, 48, 64, 3), np.uint8))
    with pytest.raises(ValueError, match="needs its image size: size=\\(width, height\\)"):
        tracker.track(np.zeros(64 * 48 * 3 // 2, np.uint8), format="nv21")
    with pytest.raises(ValueError, match="a nv21 buffer of 64x48 has 4608 bytes, not 100"):
        tracker.track(np.zeros(100, np.uint8), format="nv21", size=(64, 48))
    with pytest.raises(ValueError, match="does not match the array"):
        tracker.track(np.zeros((48, 64), np.uint8), size=(10, 10))
    with pytest.raises(ValueError, match="format="):
        tracker.track(np.zeros((48, 64), np.uint8), format="cmyk")


def test_empty_image_gives_an_empty_result(tracker):
    assert len(tracker.track(np.zeros((0, 0), np.uint8))) == 0


def test_bad_key_suggests_the_right_one():
    with pytest.raises(thirdeye.ConfigError, match=r"unknown parameter 'tracker.fvo' \(did you mean 'tracker.fov'\?\)"):
        thirdeye.Tracker(fvo=50)
    with pytest.raises(thirdeye.ConfigError, match="did you mean 'input.synthetic.trajectory.mode'"):
        thirdeye.SyntheticSource(trajectory_mod="sweep")
    with pytest.raises(thirdeye.ConfigError, match="tracker.fov"):
        thirdeye.Tracker(fov="wide")
    with pytest.raises(thirdeye.ConfigError, match="DICT_NOPE"):
        thirdeye.Tracker(aruco_dictionary="DICT_NOPE")


def test_bad_key_in_a_file_names_file_line_column(tmp_path):
    plf = tmp_path / "bad.plf"
    plf.write_text("tracker = {\n    fov = 50;\n    patternwidht = 0.05;\n}\n")
    cfg = thirdeye.Config(plf)
    with pytest.raises(thirdeye.ConfigError) as e:
        thirdeye.Tracker(cfg)
    msg = str(e.value)
    assert f"{plf}:3:5:" in msg and "did you mean 'tracker.patternwidth'" in msg
    assert "patternwidht = 0.05;" in msg  # the line quoted
    with pytest.raises(thirdeye.ConfigError, match="did you mean"):
        cfg.validate()


def test_parse_error_names_file_line_column(tmp_path):
    plf = tmp_path / "syntax.plf"
    plf.write_text("tracker = {\n    fov = ;\n}\n")
    with pytest.raises(thirdeye.ConfigError, match=f"{plf}:2:"):
        thirdeye.Config(plf)


def test_missing_files():
    with pytest.raises(thirdeye.ConfigError, match="nope.plf"):
        thirdeye.Config("nope.plf")
    with pytest.raises(thirdeye.ConfigError, match="missing-camera.yml"):
        thirdeye.Tracker(calibrationfile="missing-camera.yml")
    with pytest.raises(thirdeye.Error, match="missing.png"):
        thirdeye.ImageListSource(["missing.png"])
    with pytest.raises(thirdeye.Error, match="missing.mp4"):
        thirdeye.VideoSource("missing.mp4")
    with pytest.raises(thirdeye.Error, match="nope.yml"):
        thirdeye.Camera.from_file("nope.yml")


def test_errors_are_one_hierarchy():
    assert issubclass(thirdeye.ConfigError, thirdeye.Error)
    assert issubclass(thirdeye.Error, RuntimeError)


def test_config_type_errors():
    cfg = thirdeye.Config()
    with pytest.raises(TypeError, match="configuration value must be"):
        cfg.set("tracker.fov", object())
    with pytest.raises(KeyError, match="no such key"):
        cfg.get("tracker.fov")
    with pytest.raises(TypeError, match="type must be int, float, bool, str or list"):
        cfg.set("a", 1) or cfg.get("a", dict)


def test_bad_source_arguments():
    with pytest.raises(ValueError, match="on_error must be"):
        thirdeye.ImageListSource(["a.png"], on_error="ignore")
    with pytest.raises(ValueError, match="format="):
        thirdeye.VideoSource("a.mp4", format="xyz")
    with pytest.raises(thirdeye.Error):
        thirdeye.markers.write_sheet("/nonexistent-dir/x.pdf", "0")
    with pytest.raises(thirdeye.Error, match="id"):
        thirdeye.markers.write_sheet("x.pdf", "9999")
