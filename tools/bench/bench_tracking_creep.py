#!/usr/bin/env python3
"""How far tracked points slide along the outline, on a rendered subject where every bit of the surface is
known (make_rendered_sequence.py's vertices.npy: each skin vertex's image position per frame).

    /usr/bin/python3 tools/bench/bench_tracking_creep.py [--rendered horse|walk|dance] [--frames 10,25,49]
        [--set name=value ...]

Each point of a contour at frame 0 is tied to the skin vertex whose image position is nearest to it (within
2 px; points with none are not scored). In every later frame the point's slide is its distance to where that
vertex went. Rows: the protocol's 200-point closed outline (default settings); ten open pieces of it tracked
alone; the same pieces following the outline (track_contours' follow, no snake); and for scale the outline
redrawn from each frame's true mask (the protocol's initial contour: on the boundary, but with no memory of
which point was where). The last row is the floor: how far the tied vertices themselves end up from the true
outline (a rim point of a limb turning in depth leaves the silhouette, so even a perfect tracker slides by
that much). Prints the median and 90th percentile slide in px at the --frames. Skips (exit 0) when ../shared
is absent.
"""
import argparse
import sys

import bench_tracking_davis as davis
from bench_tracking_open_parts import at_points, boundary_distance
from make_rendered_sequence import SUBJECTS, rendered_sequence

def tie(np, points, vertices, reach=2.0):
    """Index of each point's nearest vertex (-1 beyond `reach` px)."""
    d = np.linalg.norm(points[:, None, :] - vertices[None], axis=2)
    nearest = d.argmin(1)
    return np.where(d[np.arange(len(points)), nearest] <= reach, nearest, -1)


def slides(np, tracked, ties, vertices, frames):
    """Per frame of `frames` the slides (px) of the tied points of `tracked` (F, N, 2)."""
    ok = ties >= 0
    return {f: np.linalg.norm(tracked[f][ok] - vertices[f][ties[ok]], axis=1) for f in frames}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rendered", choices=SUBJECTS, default="horse")
    ap.add_argument("--frames", default="10,25,49", help="frames to report, comma-separated")
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    args = ap.parse_args()
    report = [int(f) for f in args.frames.split(",")]
    if not (davis.SHARED / "eval" / "contour_protocol.py").exists():
        print("skipped: ../shared (protocol and DAVIS data) is absent")
        return 0
    sequence = rendered_sequence(args.rendered)
    sys.path.insert(0, str(davis.SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    import numpy as np
    from contour_mocap import cmocap

    settings = davis.make_settings(cmocap, args.set)
    follower = davis.make_settings(cmocap, ["snake=0"] + args.set)
    frame_paths, masks = cp.load_sequence(sequence)
    vertices = np.load(f"{sequence}/vertices.npy")
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in frame_paths])
    last = len(frame_paths) - 1
    outline = cp.initial_contour(masks[0], 200).astype(np.float64)
    ring = cmocap.resample_contour(outline, 500, closed=True)
    pieces = [ring[k * 50:(k + 1) * 50] for k in range(10)]
    job = dict(start_frame=0, end_frame=last)
    alone = cmocap.track_contours(frames, [dict(job, points=p, closed=False, settings=settings) for p in pieces])
    together = cmocap.track_contours(frames, [dict(job, points=outline, closed=True, settings=settings)] + [
        dict(job, points=p, closed=False, settings=follower, follow=0) for p in pieces])
    redrawn = np.array([cp.initial_contour(m, 200) for m in masks], np.float64)

    def row(name, runs, starts):
        got = {f: [] for f in report}
        tied = 0
        for run, start in zip(runs, starts):
            ties = tie(np, start, vertices[0])
            tied += int((ties >= 0).sum())
            for f, s in slides(np, np.asarray(run), ties, vertices, report).items():
                got[f].extend(s)
        cells = "  ".join(f"{np.median(got[f]):6.1f} {np.percentile(got[f], 90):6.1f}" for f in report)
        print(f"{name:30s} {tied:5d}  {cells}")

    print(f"rendered {args.rendered}: slide of tied points from their vertex, px (median, 90th percentile)")
    print(f"{'contours':30s} {'tied':>5s}  " + "  ".join(f"{'frame ' + str(f):>13s}" for f in report))
    row("closed outline (200 points)", [together[0][0]], [outline])
    row("10 open pieces alone", [r[0] for r in alone], pieces)
    row("10 pieces following", [r[0] for r in together[1:]], pieces)
    row("outline redrawn from the mask", [redrawn], [redrawn[0]])
    ties = tie(np, outline, vertices[0])
    floor = {}
    for f in report:
        floor[f] = at_points(np, boundary_distance(cv2, np, masks[f]), vertices[f][ties[ties >= 0]])
    print(f"{'floor: tied vertices off outline':30s} {int((ties >= 0).sum()):5d}  " +
          "  ".join(f"{np.median(floor[f]):6.1f} {np.percentile(floor[f], 90):6.1f}" for f in report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
