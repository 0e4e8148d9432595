"""Tracker on NumPy arrays: zero-copy, formats, ground truth, C++ parity."""

import os
import subprocess

import numpy as np
import pytest

import thirdeye


def first_frame(**kw):
    src = thirdeye.SyntheticSource(frames=1, width=640, height=480, **kw)
    return src, next(iter(src))


def test_zero_copy_gray_bgr_rgb():
    src, frame = first_frame()
    tracker = thirdeye.Tracker(camera=src.camera)
    bgr = frame.image
    assert bgr.shape == (480, 640, 3) and bgr.dtype == np.uint8
    gray = np.ascontiguousarray(bgr[:, :, 1])
    for image, fmt in ((gray, None), (bgr, None), (np.ascontiguousarray(bgr[:, :, ::-1]), "rgb")):
        result = tracker.track(image, format=fmt)
        assert tracker.last_pixels_address == image.ctypes.data
        assert sorted(m.id for m in result.markers) == [0, 1]


def test_frame_image_shares_the_frames_buffer_and_is_tracked_in_place():
    src, frame = first_frame()
    tracker = thirdeye.Tracker(camera=src.camera)
    a, b = frame.image, frame.image
    assert a.ctypes.data == b.ctypes.data  # two views of one buffer
    tracker.track(frame)
    assert tracker.last_pixels_address == a.ctypes.data


def test_strided_rows_are_read_in_place_and_give_the_same_result():
    src, frame = first_frame()
    tracker = thirdeye.Tracker(camera=src.camera)
    big = np.zeros((600, 800, 3), np.uint8)
    big[50:530, 100:740] = frame.image
    view = big[50:530, 100:740]  # rows strided, pixels contiguous within a row
    assert not view.flags.c_contiguous
    r_view = tracker.track(view)
    assert tracker.last_pixels_address == view.ctypes.data
    tracker.reset()
    r_copy = tracker.track(np.ascontiguousarray(view))
    assert [m.id for m in r_view.markers] == [m.id for m in r_copy.markers]
    for a, b in zip(r_view.markers, r_copy.markers):
        np.testing.assert_array_equal(a.corners, b.corners)


def test_arrays_not_contiguous_within_rows_are_rejected_with_a_clear_error():
    src, frame = first_frame()
    tracker = thirdeye.Tracker(camera=src.camera)
    with pytest.raises(ValueError, match=r"not contiguous within its rows.*ascontiguousarray"):
        tracker.track(frame.image[:, ::2])
    with pytest.raises(ValueError, match=r"not contiguous within its rows"):
        tracker.track(np.asfortranarray(frame.image))
    with pytest.raises(ValueError, match=r"not contiguous within its rows"):
        tracker.track(frame.image[:, :, 1])  # a channel view: pixels 3 bytes apart


def test_nv21_buffer_with_its_size_gives_the_same_result_as_grey():
    src = thirdeye.SyntheticSource(frames=1, width=640, height=480, format="nv21")
    frame = next(iter(src))
    assert frame.image.shape == (720, 640) and frame.format == "nv21"
    tracker = thirdeye.Tracker(camera=src.camera)
    flat = frame.image.reshape(-1)
    r_flat = tracker.track(flat, format="nv21", size=(640, 480))
    assert tracker.last_pixels_address == flat.ctypes.data
    tracker.reset()
    r_grey = tracker.track(np.ascontiguousarray(frame.image[:480]))
    assert [m.id for m in r_flat.markers] == [m.id for m in r_grey.markers] == [0, 1]
    for a, b in zip(r_flat.markers, r_grey.markers):
        np.testing.assert_array_equal(a.corners, b.corners)
        np.testing.assert_array_equal(a.tvec, b.tvec)


def test_results_carry_every_field():
    src, frame = first_frame()
    tracker = thirdeye.Tracker(camera=src.camera)
    r = tracker.track(frame)
    m = r.marker(0)
    assert m is not None and r.marker(99) is None
    assert m.corners.shape == (4, 2) and m.corners.dtype == np.float32
    assert m.center.shape == (2,)
    assert m.rvec.shape == (3,) and m.tvec.shape == (3,)
    assert m.model_matrix.shape == (4, 4) and m.model_matrix.dtype == np.float32
    assert 0 <= m.reprojection_error < 1 and isinstance(m.ambiguous, bool)
    assert len(m.solutions) == 2
    # model_matrix = diag(1, -1, -1, 1) [R | t]
    np.testing.assert_allclose(m.model_matrix[:3, 3], m.tvec * [1, -1, -1], rtol=1e-5)
    # The projection puts the marker centre on the undistorted centre (no distortion here).
    clip = tracker.projection_matrix() @ m.model_matrix @ np.array([0, 0, 0, 1], np.float32)
    ndc = clip[:3] / clip[3]
    px = ((ndc[0] + 1) / 2 * 640 - 0.5, (1 - ndc[1]) / 2 * 480 - 0.5)
    np.testing.assert_allclose(px, m.center, atol=0.5)
    cam = tracker.camera
    assert cam.K.shape == (3, 3) and cam.size == (640, 480)
    np.testing.assert_allclose(cam.K, src.camera.K)
    assert not r.board.found and not r.board


def test_ground_truth_round_trip():
    src = thirdeye.SyntheticSource(frames=12, width=1280, height=720, trajectory_mode="sweep",
                                   trajectory_widthmin=120)
    tracker = thirdeye.Tracker(camera=src.camera, patternwidth=0.05)
    checked = 0
    for frame in src:
        assert frame.truth is not None
        np.testing.assert_allclose(frame.truth.camera.K, src.camera.K)
        result = tracker.track(frame)
        for m in result.markers:
            t = frame.truth.marker(m.id)
            assert t is not None and t.fully_visible
            assert np.abs(m.corners - t.corners).max() < 0.5
            np.testing.assert_allclose(m.tvec, t.tvec, rtol=0.03, atol=0.002)
            checked += 1
        tracker.reset()
    assert checked >= 10


def test_synthetic_frames_are_deterministic_and_random_access():
    src = thirdeye.SyntheticSource(frames=3, width=320, height=240)
    frames = list(src)
    assert [f.index for f in frames] == [0, 1, 2]
    assert [f.media_time for f in frames] == pytest.approx([0, 1 / 30, 2 / 30])
    assert frames[0].image.ctypes.data != frames[1].image.ctypes.data  # kept frames stay intact
    np.testing.assert_array_equal(src[2].image, frames[2].image)
    again = thirdeye.SyntheticSource(frames=3, width=320, height=240)
    np.testing.assert_array_equal(next(iter(again)).image, frames[0].image)
    gt = src.ground_truth(1)
    np.testing.assert_array_equal(gt.markers[0].corners, frames[1].truth.markers[0].corners)
    np.testing.assert_allclose(gt.world_to_camera, frames[1].truth.world_to_camera)
    assert len(src) == 3
    src.seek(1)
    assert next(iter(src)).index == 1


def fmt_line(m):
    vals = [f"{m.id}"]
    vals += ["%.9g" % float(v) for v in m.corners.reshape(-1)]
    vals += ["%.17g" % float(v) for v in m.rvec] + ["%.17g" % float(v) for v in m.tvec]
    vals += ["%.17g" % m.reprojection_error, "1" if m.ambiguous else "0"]
    return " ".join(vals)


def test_results_identical_to_the_cpp_tracker():
    exe = os.environ.get("THIRDEYE_TRACK_REFERENCE")
    if not exe:
        pytest.skip("THIRDEYE_TRACK_REFERENCE not set (run through ctest)")
    overrides = ["input.size.width=800", "input.size.height=600",
                 "input.synthetic.trajectory.mode=sweep", "input.synthetic.ids=3, 7, 11",
                 "tracker.filter.enabled=true"]
    n = 8
    cpp = subprocess.run([exe, str(n)] + overrides, check=True, capture_output=True,
                         text=True).stdout.splitlines()
    src = thirdeye.SyntheticSource(frames=n, width=800, height=600, trajectory_mode="sweep",
                                   ids=[3, 7, 11])
    tracker = thirdeye.Tracker(camera=src.camera, filter_enabled=True)
    lines = []
    for frame in src:
        # The array, not the Frame: the zero-copy path; time: the pose filter's clock.
        r = tracker.track(frame.image, time=frame.media_time)
        lines.append(f"frame {r.frame_index} markers {len(r.markers)} board {int(r.board.found)}")
        lines += [fmt_line(m) for m in r.markers]
    assert sum(1 for ln in lines if not ln.startswith("frame")) >= n
    assert lines == cpp
