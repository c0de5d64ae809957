#!/usr/bin/env python3
"""Why an open contour creeps along a straight edge in a small clip scaled up (TrackSettings.min_working_size).

The scene of the native test TrackingSynthetic.OpenContourOnAStraightEdgeMovingAlongItsNormalDoesNotCreep,
made again here: a 200 x 160 clip, dark and light texture either side of a vertical edge that moves 1.5 px a
frame along its normal, and a 9-point open contour on the edge, tracked over 20 frames. Prints the largest
drift of any point along the edge and across it (from where the edge takes it) for the clip's own pixels,
scaled up to 854 px, and scaled up with the motion prediction's px settings scaled by the same factor.

    /usr/bin/python3 tools/bench/bench_small_clip_creep.py
"""
import pathlib
import sys

import cv2
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_tracking_davis import make_settings  # noqa: E402
from contour_mocap import cmocap  # noqa: E402  (bench_tracking_davis puts the built add-on on the path)

SIZE = (200, 160)
EDGE, SPEED, FRAMES = 80.0, 1.5, 21


def texture(size, mean, amplitude, seed):
    """Smooth random texture of a mean BGR colour (as tests/native/tracking_scenes.hpp makes it)."""
    noise = np.random.default_rng(seed).standard_normal((size[1], size[0], 3)).astype(np.float32)
    noise = cv2.normalize(cv2.GaussianBlur(noise, (0, 0), 2.0), None, -1.0, 1.0, cv2.NORM_MINMAX)
    return np.clip(np.float32(mean) + noise * amplitude, 0, 255).astype(np.uint8)


def edge_frames():
    left, right = texture((400, 160), (60, 60, 60), 30.0, 3), texture((400, 160), (200, 200, 200), 30.0, 4)
    frames = []
    for t in range(FRAMES):
        slide = np.float32([[1, 0, SPEED * t - 100.0], [0, 1, 0]])
        dark, light = (cv2.warpAffine(side, slide, SIZE, flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
                       for side in (left, right))
        x = int(EDGE + SPEED * t)
        light[:, :x] = dark[:, :x]
        frames.append(light)
    return frames


def main():
    frames = cmocap.InMemoryFrames(edge_frames())
    start = np.array([[EDGE - 0.5, 40.0 + 10.0 * i] for i in range(9)])
    factor = 854 / SIZE[0]
    runs = (("own pixels", ["min_working_size=0"]), ("scaled up to 854", ["min_working_size=854"]),
            (f"scaled up, lk_window {round(11 * factor)}", ["min_working_size=854", f"lk_window={round(11 * factor)}"]),
            ("scaled up, lk_window 31", ["min_working_size=854", "lk_window=31"]),
            (f"scaled up, feature_band {round(15 * factor)}", ["min_working_size=854", f"feature_band={round(15 * factor)}"]))
    for name, sets in runs:
        points, _, _ = cmocap.track_contour(frames, 0, start, FRAMES - 1, closed=False, settings=make_settings(cmocap, sets))
        points = np.asarray(points)
        along = np.abs(points[:, :, 1] - start[None, :, 1]).max()
        across = np.abs(points[:, :, 0] - (start[None, :, 0] + SPEED * np.arange(FRAMES)[:, None])).max()
        print(f"{name:32s} largest drift along the edge {along:5.2f} px, across it {across:5.2f} px")
    return 0


if __name__ == "__main__":
    sys.exit(main())
