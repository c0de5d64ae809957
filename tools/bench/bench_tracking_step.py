#!/usr/bin/env python3
"""One tracking step from each frame's true outline to the next frame, scored with the shared protocol.

The ceiling of what per-frame refinement gives before any drift: for each frame f (every --every-th of the
sequence, f + 1 must exist) the protocol's 200-point contour of mask f is tracked one step into frame f + 1 by
cmocap.track_step (colours learned at f from that contour, as at a key), and the result is scored against
mask f + 1 (DAVIS boundary F, its precision and recall). Each configuration is a comma-separated list of
TrackSettings overrides (as bench_tracking_davis.py's --set); all run on the same frames in one run:

    /usr/bin/python3 tools/bench/bench_tracking_step.py [--sequence DIR] [--every K] [--variant V]
        --config NAME=name=value,name=value [--config ...]

e.g. --config prediction=segment=0,snake=0 --config search=snake=0 --config default=
(an empty list is the defaults). --true-prediction gives every step the true outline of frame f + 1 as its
prediction (motion prediction off, the contour of mask f + 1 as the constant-velocity guess: what the
refinement alone loses from a perfect prediction). Prints mean F, precision and recall per configuration and
the per-frame F.
Skips (exit 0) when ../shared is absent.
"""
import argparse
import pathlib
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import bench_tracking_davis as davis  # noqa: E402  (settings overrides, variants, paths)


def prf(points, mask, cp, np, cv2):
    """F, precision and recall of the polyline against the mask boundary (as cp.score_frame computes F)."""
    h, w = mask.shape
    tol = int(np.ceil(0.008 * np.hypot(h, w)))
    gt = cp._boundary_image(mask)
    drawn = np.zeros_like(mask)
    cv2.polylines(drawn, [np.round(points).astype(np.int32)], True, 1, 1)
    d_gt = cv2.distanceTransform(1 - gt, cv2.DIST_L2, 5)
    d_drawn = cv2.distanceTransform(1 - drawn, cv2.DIST_L2, 5)
    precision = float((d_gt[drawn > 0] <= tol).mean()) if drawn.any() else 0.0
    recall = float((d_drawn[gt > 0] <= tol).mean()) if gt.any() else 0.0
    return cp.score_frame(points, mask)[0], precision, recall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sequence", default=str(davis.SHARED / "data" / "davis" / "horsejump-high"))
    ap.add_argument("--every", type=int, default=1, help="step from every K-th frame")
    ap.add_argument("--variant", choices=["reversed", "every2", "reversed-every2"])
    ap.add_argument("--config", action="append", default=[], help="NAME=overrides (comma-separated name=value)")
    ap.add_argument("--true-prediction", action="store_true", help="predict each step by the next frame's true outline")
    args = ap.parse_args()
    if not (davis.SHARED / "eval" / "contour_protocol.py").exists() or not pathlib.Path(args.sequence).is_dir():
        print("skipped: ../shared (protocol and DAVIS data) is absent")
        return 0
    workdir = tempfile.TemporaryDirectory()
    if args.variant:
        args.sequence = davis.variant_sequence(args.sequence, args.variant, workdir.name)
    sys.path.insert(0, str(davis.SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    import numpy as np
    from contour_mocap import cmocap

    paths, masks = cp.load_sequence(args.sequence)
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths])
    starts = list(range(0, len(paths) - 1, args.every))
    configs = [c.split("=", 1) for c in (args.config or ["default="])]
    rows = {}
    for name, overrides in configs:
        extra = ["predict_motion=0"] if args.true_prediction else []
        settings = davis.make_settings(cmocap, [o for o in overrides.split(",") if o] + extra)
        scores, t0 = [], time.perf_counter()
        for f in starts:
            points = cp.initial_contour(masks[f], 200).astype("float64")
            previous = None
            if args.true_prediction:  # the constant-velocity guess, 2 points - previous, is then the truth
                previous = 2.0 * points - cp.initial_contour(masks[f + 1], 200).astype("float64")
            out, _, _ = cmocap.track_step(frames, f, f + 1, points, previous=previous, closed=True, settings=settings)
            scores.append(prf(np.asarray(out), masks[f + 1], cp, np, cv2))
        rows[name] = (np.array(scores), time.perf_counter() - t0)
    print(f"{len(starts)} steps from frames {starts[0]}..{starts[-1]} (every {args.every}) of {pathlib.Path(args.sequence).name}")
    print(f"{'config':24s} {'mean F':>7s} {'min F':>6s} {'prec.':>6s} {'recall':>6s} {'s':>5s}")
    for name, (s, secs) in rows.items():
        print(f"{name:24s} {s[:, 0].mean():7.3f} {s[:, 0].min():6.3f} {s[:, 1].mean():6.3f} {s[:, 2].mean():6.3f} {secs:5.1f}")
    print("per-frame F (frame of the step's end):")
    for name, (s, _) in rows.items():
        print(f"{name:24s} " + " ".join(f"{f + 1}:{v:.2f}" for f, v in zip(starts, s[:, 0])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
