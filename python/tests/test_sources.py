"""Input sources as iterators, cameras, calibration, marker sheets."""

import numpy as np
import pytest

import thirdeye
from conftest import shared_data


def test_image_list_source_iterates_with_timestamps():
    photos = shared_data("photos")
    files = sorted(str(p) for p in photos.glob("*.jpg"))[:2]
    src = thirdeye.ImageListSource(files, fps=10)
    frames = list(src)
    assert [f.index for f in frames] == [0, 1]
    assert [f.media_time for f in frames] == pytest.approx([0.0, 0.1])
    assert frames[0].timestamp <= frames[1].timestamp
    assert frames[0].image.ndim == 3 and frames[0].origin.endswith(files[0].split("/")[-1])
    assert src.info["mode"] == "image" and len(src) == 2
    grey = next(iter(thirdeye.ImageListSource(files[:1], format="gray")))
    assert grey.image.ndim == 2 and grey.format == "gray"


def test_tracking_a_photo():
    photo = shared_data("photos/singlemarkersoriginal.jpg")
    frame = next(iter(thirdeye.ImageListSource([photo])))
    cam = thirdeye.Camera.from_file(shared_data("calibration/opencv_tutorial_camera.yml"))
    r = thirdeye.Tracker(camera=cam).track(frame)
    assert len(r.markers) >= 3


def test_video_source(tmp_path):
    cv2 = pytest.importorskip("cv2", reason="python3-opencv not installed: no video to write")
    path = tmp_path / "clip.avi"
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 25, (320, 240))
    src = thirdeye.SyntheticSource(frames=5, width=320, height=240)
    for f in src:
        w.write(f.image)
    w.release()
    frames = list(thirdeye.VideoSource(path))
    assert len(frames) == 5 and frames[4].media_time == pytest.approx(4 / 25)


def test_open_source_from_a_config():
    cfg = thirdeye.Config.from_string("input = { mode = synthetic; size = { width = 160; height = 120; } }")
    src = thirdeye.open_source(cfg, synthetic_frames=2)
    assert [f.size for f in src] == [(160, 120), (160, 120)]


def test_camera_from_matrix_and_file():
    K = np.array([[500, 0, 319.5], [0, 500, 239.5], [0, 0, 1]])
    cam = thirdeye.Camera(K, distortion=[0.1, 0, 0, 0, 0], size=(640, 480))
    np.testing.assert_array_equal(cam.K, K)
    assert cam.distortion[0] == 0.1 and cam.size == (640, 480) and cam.fx == 500
    with pytest.raises(ValueError, match="3x3"):
        thirdeye.Camera(np.eye(4))
    c = thirdeye.Camera.from_file(shared_data("calibration/opencv_tutorial_camera.yml"))
    assert c.K[2, 2] == 1 and c.fx > 0
    g = thirdeye.Camera.from_fov(90, (200, 100))
    assert g.fx == pytest.approx(100, rel=0.01)


def test_calibrate_from_the_chessboard_photos():
    folder = shared_data("calibration/chessboard_9x6")
    r = thirdeye.calibrate([str(folder)], size=(9, 6))
    assert r.used_views >= 3 and 0 < r.rms < 1.0
    assert r.camera.K.shape == (3, 3) and r.camera.size is not None
    assert all(v.status for v in r.views)
    with pytest.raises(thirdeye.Error, match="pattern"):
        thirdeye.calibrate([np.zeros((240, 320), np.uint8)] * 3, size=(9, 6))


def test_write_sheet_and_board(tmp_path):
    files = thirdeye.markers.write_sheet(tmp_path / "m.png", [0, 1, 2], dpi=50)
    assert files and all((tmp_path / f).exists() or __import__("os").path.exists(f) for f in files)
    board = thirdeye.markers.write_board(tmp_path / "b.pdf", "grid", size=(3, 4))
    assert any(f.endswith(".plf") for f in board)
