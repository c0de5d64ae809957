#!/usr/bin/env python3
"""Open contours over parts on DAVIS horsejump-high: how well pieces of an outline are tracked.

The shared protocol scores one closed contour around the whole object. Artists also draw open contours along
parts (a leg's outline, the back): this cuts the frame-0 mask's outline into --pieces pieces of --points
points, tracks them as open contours together from frame 0 (unassisted, default settings), and reports per
frame the share of points within the protocol's tolerance (ceil(0.008 x diagonal) px) of the true boundary,
their mean distance to it and how evenly they stay spread (largest gap between neighbours over the median), with the closed whole outline's points (same protocol, 200 points) for comparison.
The same pieces are then tracked once more together with the whole outline, each following it (track_contours'
"follow"): their motion prediction is the outline's motion, and no snake (snake=False, as docs/api.md advises
for followers on the followed outline).

    /usr/bin/python3 tools/bench/bench_tracking_open_parts.py [--pieces 10] [--points 50] [--set name=value ...]
        [--sequence DIR | --rendered walk|dance|horse] [--keys K] [--overlay IMAGE [--overlay-frame F]]

--keys K gives the pieces (not the outline) keys every K frames: their points there from a run without keys,
each moved to the nearest true boundary pixel (as the shared protocol makes its keys); key frames are not
scored. --overlay writes a picture of frame F (default 30): the pieces alone above, following below, each
piece in its own colour over the true boundary (white).

Skips (exit 0) when ../shared is absent.
"""
import argparse
import sys

import bench_tracking_davis as davis
from make_rendered_sequence import SUBJECTS, rendered_sequence


def boundary_distance(cv2, np, mask):
    """Distance (px) of every pixel to the mask's outer boundary."""
    boundary = np.zeros_like(mask)
    cv2.drawContours(boundary, cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0], -1, 1, 1)
    return cv2.distanceTransform(1 - boundary, cv2.DIST_L2, 5)


def at_points(np, image, points):
    """`image` read at the pixels nearest to `points` (N, 2), clamped to the image."""
    h, w = image.shape[:2]
    x = np.clip(np.round(points[:, 0]).astype(int), 0, w - 1)
    y = np.clip(np.round(points[:, 1]).astype(int), 0, h - 1)
    return image[y, x]


def scores(cv2, np, masks, tracked, tol, skip=()):
    """Per frame 1.. the share of points within tol px of the true boundary and their mean distance (NaN for
    the frames in `skip`)."""
    within, mean = [], []
    for f in range(1, len(masks)):
        if f in skip:
            within.append(np.nan), mean.append(np.nan)
            continue
        d = at_points(np, boundary_distance(cv2, np, masks[f]), np.concatenate([t[f] for t in tracked]))
        within.append(float((d <= tol).mean()))
        mean.append(float(d.mean()))
    return np.array(within), np.array(mean)


def gap_spread(np, runs, skip=()):
    """Per contour and frame 1.. (but those in `skip`): the largest gap between neighbouring points over the
    median gap."""
    out = []
    for points in runs:
        gaps = np.linalg.norm(np.diff(np.asarray(points), axis=1), axis=2)
        out.extend(g.max() / max(np.median(g), 1e-9) for f, g in enumerate(gaps) if f > 0 and f not in skip)
    return np.array(out)


PIECE_COLOURS = ((0, 0, 255), (0, 200, 0), (255, 0, 0), (0, 220, 255), (255, 0, 255), (255, 255, 0), (0, 128, 255),
                 (128, 0, 255), (255, 128, 0), (128, 255, 0))


def overlay(cv2, np, frame, mask, rows):
    """The frame once per row of pieces (a list of (N, 2) arrays), stacked, over the mask's outline."""
    out = []
    for pieces in rows:
        img = frame.copy()
        cv2.drawContours(img, cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)[0], -1, (255, 255, 255), 1)
        for k, points in enumerate(pieces):
            p = np.round(np.asarray(points)).astype(np.int32)
            colour = PIECE_COLOURS[k % len(PIECE_COLOURS)]
            cv2.polylines(img, [p], False, colour, 2)
            for q in p[::3]:
                cv2.circle(img, (int(q[0]), int(q[1])), 2, colour, -1)
        out.append(img)
    return np.vstack(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sequence", default=str(davis.SHARED / "data" / "davis" / "horsejump-high"))
    ap.add_argument("--rendered", choices=SUBJECTS,
                    help="a rendered subject instead of --sequence (make_rendered_sequence.py; rendered once)")
    ap.add_argument("--pieces", type=int, default=10)
    ap.add_argument("--points", type=int, default=50)
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    ap.add_argument("--keys", type=int, default=0, help="keys on the pieces every K frames (0: none)")
    ap.add_argument("--overlay", help="write a picture of the pieces alone and following here (PNG or JPEG)")
    ap.add_argument("--overlay-frame", type=int, default=30)
    args = ap.parse_args()
    if not (davis.SHARED / "eval" / "contour_protocol.py").exists():
        print("skipped: ../shared (protocol and DAVIS data) is absent")
        return 0
    if args.rendered:
        args.sequence = rendered_sequence(args.rendered)
    sys.path.insert(0, str(davis.SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    import numpy as np
    from contour_mocap import cmocap

    settings = davis.make_settings(cmocap, args.set)
    frame_paths, masks = cp.load_sequence(args.sequence)
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in frame_paths])
    last = len(frame_paths) - 1
    blobs, _ = cv2.findContours(masks[0], cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    outline = max(blobs, key=cv2.contourArea)[:, 0, :].astype(np.float64)
    n = len(outline)
    pieces = [cmocap.resample_contour(outline[k * n // args.pieces:(k + 1) * n // args.pieces + 1], args.points,
                                      closed=False) for k in range(args.pieces)]
    keys = set(range(args.keys, last + 1, args.keys)) if args.keys else set()

    def track(jobs):
        """track_contours on `jobs`, then again with keys on the pieces (the jobs without `follow` or with)."""
        runs = cmocap.track_contours(frames, jobs)
        if not keys:
            return runs
        for job, run in zip(jobs, runs):
            if not job["closed"]:
                job["keys"] = {k: cp.snap(np.asarray(run[0][k], np.float32), masks[k]).astype(np.float64) for k in keys}
        return cmocap.track_contours(frames, jobs)

    open_runs = track([dict(points=p, start_frame=0, end_frame=last, closed=False, settings=settings) for p in pieces])
    whole_job = dict(points=cp.initial_contour(masks[0], 200).astype("float64"), start_frame=0, end_frame=last,
                     closed=True, settings=settings)
    follower = davis.make_settings(cmocap, ["snake=0"] + args.set)
    together = track([whole_job] + [dict(points=p, start_frame=0, end_frame=last, closed=False, settings=follower,
                                         follow=0) for p in pieces])
    whole = together[0][0]
    h, w = masks[0].shape
    tol = int(np.ceil(0.008 * np.hypot(h, w)))
    rows = (("open pieces", scores(cv2, np, masks, [np.asarray(r[0]) for r in open_runs], tol, keys)),
            ("pieces following whole", scores(cv2, np, masks, [np.asarray(r[0]) for r in together[1:]], tol, keys)),
            ("closed whole outline", scores(cv2, np, masks, [np.asarray(whole)], tol, keys)))
    print(f"{args.pieces} open pieces x {args.points} points{f', keys every {args.keys}' if keys else ''}; "
          f"share of points within {tol} px of the true boundary")
    print(f"{'contours':22s} {'mean':>6s} {'min':>6s} {'f1-10':>6s} {'f11-25':>6s} {'f26-49':>6s} {'mean px':>8s}"
          f" {'gaps':>5s} {'p95':>5s}")
    spreads = (gap_spread(np, [r[0] for r in open_runs], keys), gap_spread(np, [r[0] for r in together[1:]], keys),
               gap_spread(np, [np.concatenate([whole, whole[:, :1]], axis=1)], keys))
    for (name, (within, mean)), spread in zip(rows, spreads):
        print(f"{name:22s} {np.nanmean(within):6.3f} {np.nanmin(within):6.3f} {np.nanmean(within[:10]):6.3f} "
              f"{np.nanmean(within[10:25]):6.3f} {np.nanmean(within[25:]):6.3f} {np.nanmean(mean):8.1f}"
              f" {spread.mean():5.2f} {np.percentile(spread, 95):5.2f}")
    print("gaps: per contour and frame its largest gap between neighbouring points over its median gap (1: even; "
          "points bunched up make it large), mean and 95th percentile")
    if args.overlay:
        f = args.overlay_frame
        picture = overlay(cv2, np, cv2.imread(frame_paths[f]), masks[f],
                          [[r[0][f] for r in open_runs], [r[0][f] for r in together[1:]]])
        cv2.imwrite(args.overlay, picture)
        print(f"wrote {args.overlay} (frame {f}: the pieces alone above, following the outline below)")
    # Does the confidence flag the lost pieces? Per piece and frame: its share within tolerance against its
    # confidence.
    share, confidence = [], []
    for r in open_runs:
        within, _ = scores(cv2, np, masks, [np.asarray(r[0])], tol, keys)
        share.extend(within[~np.isnan(within)])
        confidence.extend(c for f, c in enumerate(np.asarray(r[1])) if f > 0 and f not in keys)
    share, confidence = np.array(share), np.array(confidence)
    lost, held = share < 0.2, share >= 0.8
    print(f"confidence of the open pieces: correlation with their share {np.corrcoef(share, confidence)[0, 1]:.2f}; "
          f"mean {confidence[lost].mean():.2f} where lost (share < 0.2, {int(lost.sum())} piece-frames), "
          f"{confidence[held].mean():.2f} where held (share >= 0.8, {int(held.sum())})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
