"""The GIL is released while tracking; memory stays flat over many calls."""

import os
import sys
import threading
import time
import tracemalloc

import numpy as np
import pytest

import thirdeye


def big_frame():
    src = thirdeye.SyntheticSource(frames=1, width=1920, height=1080)
    return src, next(iter(src)).image


def test_another_thread_runs_while_track_runs():
    # 3840x2160 and a full-resolution, thorough search: long enough (about 80 ms
    # on an idle core; 1080p took 19 ms) to see the other thread run.
    src = thirdeye.SyntheticSource(frames=1, width=3840, height=2160)
    image = next(iter(src)).image
    tracker = thirdeye.Tracker(camera=src.camera, aruco_fast=False)
    tracker.track(image)  # warm up
    stamps = []
    stop = threading.Event()

    def worker():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)  # each stamp needs the GIL, and takes >= 1 ms

    th = threading.Thread(target=worker)
    th.start()
    try:
        best = 0
        for _ in range(3):
            t0 = time.perf_counter()
            tracker.track(image)
            t1 = time.perf_counter()
            inside = sum(1 for s in stamps if t0 < s < t1)
            assert t1 - t0 > 0.02, "track() too short to tell"
            best = max(best, inside)
    finally:
        stop.set()
        th.join()
    # Held GIL: at most a stamp or two just before/after the C++ call.
    assert best >= 5, f"only {best} stamps of the other thread during track()"


@pytest.mark.skipif((os.cpu_count() or 1) < 4, reason="needs >= 4 cores for a timing comparison")
def test_two_threads_track_faster_than_one():
    src, image = big_frame()
    trackers = [thirdeye.Tracker(camera=src.camera) for _ in range(2)]
    for t in trackers:
        t.track(image)
    n = 8

    def run(t, k):
        for _ in range(k):
            t.track(image)

    t0 = time.perf_counter()
    run(trackers[0], 2 * n)
    serial = time.perf_counter() - t0
    threads = [threading.Thread(target=run, args=(t, n)) for t in trackers]
    t0 = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    parallel = time.perf_counter() - t0
    assert parallel < 0.8 * serial, f"parallel {parallel:.3f} s vs serial {serial:.3f} s"


def test_one_tracker_shared_by_threads_does_not_crash():
    src = thirdeye.SyntheticSource(frames=1, width=320, height=240)
    frame = next(iter(src))
    tracker = thirdeye.Tracker(camera=src.camera)
    errors = []

    def run():
        try:
            for _ in range(50):
                assert len(tracker.track(frame.image)) == 2
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=run) for _ in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_memory_flat_over_10000_calls():
    src = thirdeye.SyntheticSource(frames=1, width=320, height=240)
    image = next(iter(src)).image
    tracker = thirdeye.Tracker(camera=src.camera)

    def calls(k):
        for _ in range(k):
            r = tracker.track(image)
            for m in r.markers:
                m.corners, m.model_matrix, m.rvec
    calls(500)  # buffers and caches reach their size
    tracemalloc.start()
    rss0 = rss_bytes()
    snap0 = tracemalloc.take_snapshot()
    calls(10000)
    snap1 = tracemalloc.take_snapshot()
    rss1 = rss_bytes()
    tracemalloc.stop()
    py_growth = sum(s.size_diff for s in snap1.compare_to(snap0, "filename"))
    assert py_growth < 256 * 1024, f"Python heap grew by {py_growth} bytes"
    assert rss1 - rss0 < 8 * 1024 * 1024, f"RSS grew by {(rss1 - rss0) / 1e6:.1f} MB"
