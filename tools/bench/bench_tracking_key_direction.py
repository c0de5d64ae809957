#!/usr/bin/env python3
"""Keys drawn another way than the contour: DAVIS horsejump-high tracked from frame 0's mask outline to a key at
frame 10 (its mask outline, 200 points) given as it is, drawn backwards, started a quarter of the way round,
and both; mean and lowest F (the shared protocol's score) over frames 1-9, and the mean confidence.

    /usr/bin/python3 tools/bench/bench_tracking_key_direction.py
"""
import pathlib
import sys

import cv2
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "build" / "addon"))
SHARED = next((d / "shared" for d in ROOT.parents if (d / "shared" / "eval").is_dir()), ROOT.parent / "shared")
from contour_mocap import cmocap  # noqa: E402


def main():
    if not (SHARED / "eval" / "contour_protocol.py").exists():
        print("skipped: ../shared is absent")
        return 0
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    paths, masks = cp.load_sequence(str(SHARED / "data" / "davis" / "horsejump-high"))
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths[:11]])
    start = cp.initial_contour(masks[0], 200).astype(np.float64)
    key = cp.initial_contour(masks[10], 200).astype(np.float64)
    for name, given in (("as given", key), ("drawn backwards", key[::-1].copy()),
                        ("started a quarter round", np.roll(key, 50, 0)),
                        ("both", np.roll(key, 100, 0)[::-1].copy())):
        points, confidence, _ = cmocap.track_contour(frames, 0, start, 10, keys={10: given})
        f = [cp.score_frame(points[t], masks[t])[0] for t in range(1, 10)]
        print(f"{name:24s} mean F {np.mean(f):.3f}  lowest {np.min(f):.3f}  confidence {np.mean(confidence[1:10]):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
