#!/usr/bin/env python3
"""A contour's numbering through a collapse: DAVIS horsejump-high with a post in front (bench_tracking_davis.py's
`--perturb occlude`, 8 % of the image wide by default), the 200-point outline of frame 0's mask tracked
unassisted to the last frame. Prints mean F (the shared protocol's score), the signed area at frames 20-34
(where the post splits the horse and the region collapses) and how well the last frame's points fit frame 0's
as numbered and numbered backwards (centred and scaled to unit RMS radius, the best start for backwards; mean
distance): a contour numbered anew fits better backwards.

    /usr/bin/python3 tools/bench/bench_tracking_numbering.py [--occluder-width SHARE]
"""
import argparse
import pathlib
import sys
import tempfile

import cv2
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "build" / "addon"))
sys.path.insert(0, str(ROOT / "tools" / "bench"))
SHARED = next((d / "shared" for d in ROOT.parents if (d / "shared" / "eval").is_dir()), ROOT.parent / "shared")
from contour_mocap import cmocap  # noqa: E402


def signed_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def normalised(p):
    q = p - p.mean(0)
    return q / np.sqrt((q ** 2).sum(1).mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--occluder-width", type=float, default=0.08)
    args = ap.parse_args()
    if not (SHARED / "eval" / "contour_protocol.py").exists():
        print("skipped: ../shared is absent")
        return 0
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    import bench_tracking_davis as davis
    with tempfile.TemporaryDirectory() as work:
        seq = davis.perturbed_sequence(str(SHARED / "data" / "davis" / "horsejump-high"), "occlude", work,
                                       occluder=args.occluder_width)
        paths, masks = cp.load_sequence(seq)
        frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths])
    start = cp.initial_contour(masks[0], 200).astype(np.float64)
    points, _, _ = cmocap.track_contour(frames, 0, start, len(paths) - 1)
    scores = [cp.score_frame(points[t], masks[t])[0] for t in range(1, len(paths))]
    print(f"post {args.occluder_width:.0%} wide: mean F {np.mean(scores):.3f}, lowest {np.min(scores):.3f}")
    print("signed area, px^2: " + " ".join(f"{t}:{signed_area(points[t]):.0f}" for t in range(20, 35)))
    first, last = normalised(points[0]), normalised(points[-1])
    as_numbered = np.linalg.norm(first - last, axis=1).mean()
    backwards = min(np.linalg.norm(first - np.roll(last[::-1], k, 0), axis=1).mean() for k in range(len(last)))
    print(f"last frame against frame 0: as numbered {as_numbered:.3f}, backwards {backwards:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
