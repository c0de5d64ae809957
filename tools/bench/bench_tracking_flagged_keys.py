#!/usr/bin/env python3
"""Where should the artist correct? Keys placed where the tracker's confidence is lowest, against keys spread
evenly, on DAVIS horsejump-high (or a variant or perturbation, as in bench_tracking_davis.py).

A simulated artist corrects one frame per round: the contour there is replaced by the tracked points moved
onto the true boundary (the shared protocol's snap, as its assisted keys are made), and the clip is tracked
again from frame 0's outline with every key so far (cmocap.track_contour with keys, as the add-on tracks).
Three ways of choosing the frame:
  confidence - the frame with the lowest confidence that is not a key yet (what a "check these frames" list
               offers);
  worst      - the frame with the lowest true F (an oracle: the best any flagging could do);
  even       - for N keys, frames evenly spread over the clip, keyed in time order (the protocol's assisted
               mode uses 4: frames 10, 20, 30, 40).
Each row is the mean boundary F over frames 1..last, a key frame counting with its corrected contour's F, the
lowest frame, and how many frames are below 0.75, after N corrections.

    /usr/bin/python3 tools/bench/bench_tracking_flagged_keys.py [--keys N] [--variant V] [--perturb P]
        [--occluder-width W] [--set name=value ...]

Skips (exit 0) when ../shared is absent.
"""
import argparse
import pathlib
import sys
import tempfile

import bench_tracking_davis as davis


def tracked(cmocap, frames, start, last, keys, settings):
    points, confidence, _ = cmocap.track_contour(frames, 0, start, last, keys=dict(keys), settings=settings)
    return points, confidence


def scores(cp, np, points, masks, keys):
    """Per frame 1..last: F of the key's contour at a key, of the tracked contour elsewhere."""
    return np.array([cp.score_frame(keys.get(f, points[f]), masks[f])[0] for f in range(1, len(masks))])


def greedy(cmocap, cp, np, frames, masks, settings, rounds, choose):
    """Rows after 0..rounds corrections, each at the frame `choose(F, confidence, keys)` picks."""
    last = len(masks) - 1
    start = cp.initial_contour(masks[0]).astype(np.float64)
    keys, rows = {}, []
    for r in range(rounds + 1):
        points, confidence = tracked(cmocap, frames, start, last, keys, settings)
        f_scores = scores(cp, np, points, masks, keys)
        rows.append(f_scores)
        if r < rounds:
            f = choose(f_scores, confidence, keys)
            keys[f] = cp.snap(points[f], masks[f]).astype(np.float64)
    return rows


def spread_frames(count, last):
    """`count` frames spread evenly over 1..last, in time order."""
    return sorted({round(last * (i + 1) / (count + 1)) for i in range(count)})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--keys", type=int, default=6, help="corrections, at most")
    ap.add_argument("--variant", choices=davis.VARIANTS)
    ap.add_argument("--perturb", choices=davis.PERTURBATIONS)
    ap.add_argument("--occluder-width", type=float, default=0.05)
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    args = ap.parse_args()
    seq = davis.SHARED / "data" / "davis" / "horsejump-high"
    if not (davis.SHARED / "eval" / "contour_protocol.py").exists() or not seq.is_dir():
        print("skipped: ../shared (protocol and DAVIS data) is absent")
        return 0
    sys.path.insert(0, str(davis.SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    import numpy as np
    from contour_mocap import cmocap

    with tempfile.TemporaryDirectory() as tmp:
        seq = str(seq)
        if args.variant:
            seq = davis.variant_sequence(seq, args.variant, tmp + "/v")
        if args.perturb:
            seq = davis.perturbed_sequence(seq, args.perturb, tmp + "/p", occluder=args.occluder_width)
        paths, masks = cp.load_sequence(seq)
        frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths])
        settings = davis.make_settings(cmocap, args.set)

        def lowest(values, keys):
            return min((f for f in range(1, len(masks)) if f not in keys), key=lambda f: values[f])

        by_confidence = greedy(cmocap, cp, np, frames, masks, settings, args.keys,
                               lambda F, conf, keys: lowest(conf, keys))
        by_truth = greedy(cmocap, cp, np, frames, masks, settings, args.keys,
                          lambda F, conf, keys: lowest(np.r_[np.inf, F], keys))
        spread = [by_confidence[0]]
        for n in range(1, args.keys + 1):  # keyed in time order, as the protocol keys
            plan = spread_frames(n, len(masks) - 1)
            spread.append(greedy(cmocap, cp, np, frames, masks, settings, len(plan),
                                 lambda F, conf, keys, plan=plan: plan[len(keys)])[-1])

    print(f"{pathlib.Path(seq).name}: mean F over frames 1..{len(masks) - 1} (lowest frame, frames below 0.75) after N corrections")
    print(f"{'N':>2s} {'confidence':>22s} {'worst (oracle)':>22s} {'even':>22s}")
    for n in range(args.keys + 1):
        cells = [f"{r[n].mean():.3f} ({r[n].min():.3f}, {int((r[n] < 0.75).sum()):2d})" for r in (by_confidence, by_truth, spread)]
        print(f"{n:2d} " + " ".join(f"{c:>22s}" for c in cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
