"""Python call overhead of thirdeye.Tracker.track() on 1920x1080 frames.

For each call the wall time seen from Python (time.perf_counter around
track()) is compared with the C++ tracker's own time inside the same call
(Tracker.last_track_seconds): the difference is what the binding costs —
argument checks, wrapping the array, releasing and retaking the GIL,
copying the result. Prints both and their ratio.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/overhead.py [--frames N] [--repeat R]
"""

import argparse
import statistics
import sys
import time

import thirdeye


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10, help="distinct synthetic frames")
    ap.add_argument("--repeat", type=int, default=10, help="track() calls per frame")
    ap.add_argument("--format", default="bgr", help="bgr, gray or nv21")
    a = ap.parse_args()

    src = thirdeye.SyntheticSource(frames=a.frames, width=1920, height=1080, format=a.format)
    frames = [f for f in src]
    images = [f.image.reshape(-1) if a.format == "nv21" else f.image for f in frames]
    kw = {"format": "nv21", "size": (1920, 1080)} if a.format == "nv21" else {}
    tracker = thirdeye.Tracker(camera=src.camera)
    for image in images:  # warm up: buffers, caches
        tracker.track(image, **kw)

    py_total = cpp_total = 0.0
    overheads = []
    found = 0
    for _ in range(a.repeat):
        for image in images:
            t0 = time.perf_counter()
            r = tracker.track(image, **kw)
            t1 = time.perf_counter()
            cpp = tracker.last_track_seconds
            py_total += t1 - t0
            cpp_total += cpp
            overheads.append((t1 - t0) - cpp)
            found += len(r.markers)
    n = len(overheads)
    cpp_ms = 1e3 * cpp_total / n
    py_ms = 1e3 * py_total / n
    over_us = 1e6 * (py_total - cpp_total) / n
    ratio = (py_total - cpp_total) / cpp_total
    print(f"frames: {a.frames} x {a.repeat} calls, 1920x1080 {a.format}, {found / n:.1f} markers per frame")
    print(f"C++ track(), inside the call:  {cpp_ms:8.3f} ms per frame")
    print(f"Python track(), wall:          {py_ms:8.3f} ms per frame")
    print(f"overhead per call: mean {over_us:.1f} us, median "
          f"{1e6 * statistics.median(overheads):.1f} us")
    print(f"overhead ratio: {100 * ratio:.3f} % of the C++ time (target <= 3 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
