#!/usr/bin/env python3
"""Pictures of what the tracker gets wrong on a DAVIS sequence: tracked contour (red, points as dots) over
the true boundary (green) on chosen or the worst frames, with each frame's boundary F.

    /usr/bin/python3 tools/bench/davis_overlay.py [--sequence DIR] [--keys K] [--variant ...] [--perturb ...] [--worst N]
        [--frames 12,17] [--set name=value ...] [--points N] [--out DIR] [--crop]

Runs the shared protocol (as bench_tracking_davis.py does) and writes one PNG per frame to --out
(default /tmp/davis_overlay). --crop cuts each picture to the object's box. Skips when ../shared is absent.
"""
import argparse
import pathlib
import sys
import tempfile

import bench_tracking_davis as bench


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sequence", default=str(bench.SHARED / "data" / "davis" / "horsejump-high"))
    ap.add_argument("--keys", type=int, default=10, help="key every K frames (0: unassisted)")
    ap.add_argument("--variant", choices=bench.VARIANTS)
    ap.add_argument("--size", help="WxH: the frames resampled first, as bench_tracking_davis.py --size (after --variant)")
    ap.add_argument("--perturb", choices=bench.PERTURBATIONS, help="as bench_tracking_davis.py --perturb (after --size)")
    ap.add_argument("--occluder-width", type=float, default=0.05, help="--perturb occlude: the post's share of the width")
    ap.add_argument("--worst", type=int, default=4, help="draw the N worst frames")
    ap.add_argument("--frames", help="comma-separated frames to draw instead")
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    ap.add_argument("--points", type=int, default=200, help="the protocol's contour points (as bench_tracking_davis.py)")
    ap.add_argument("--out", default="/tmp/davis_overlay")
    ap.add_argument("--crop", action="store_true")
    args = ap.parse_args()
    if not (bench.SHARED / "eval" / "contour_protocol.py").exists():
        print("skipped: ../shared is absent")
        return 0
    if args.variant:
        workdir = tempfile.TemporaryDirectory()
        args.sequence = bench.variant_sequence(args.sequence, args.variant, workdir.name)
    if args.size:
        size_dir = tempfile.TemporaryDirectory()
        args.sequence = bench.resized_sequence(args.sequence, tuple(int(v) for v in args.size.split("x")), size_dir.name)
    if args.perturb:
        perturb_dir = tempfile.TemporaryDirectory()
        args.sequence = bench.perturbed_sequence(args.sequence, args.perturb, perturb_dir.name,
                                                 occluder=args.occluder_width)
    sys.path.insert(0, str(bench.SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    import numpy as np
    from contour_mocap import cmocap

    settings = bench.make_settings(cmocap, args.set)
    tracked = {}
    inner = bench.cmocap_tracker(cmocap, settings, {})

    def track_segment(frame_paths, start, end, points):
        out = inner(frame_paths, start, end, points)
        for k, f in enumerate(range(start + 1, end + 1)):
            tracked[f] = np.asarray(out[k])
        return out

    result = cp.run(track_segment, args.sequence, key_every=args.keys, n=args.points)
    per_frame = {int(k): v["F"] for k, v in result["per_frame"].items()}
    print(f"mean F {result['mean_F']:.3f}, min {result['min_F']:.3f}")
    frames = ([int(f) for f in args.frames.split(",")] if args.frames
              else sorted(per_frame, key=per_frame.get)[:args.worst])
    paths, masks = cp.load_sequence(args.sequence)
    out_dir = pathlib.Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    for f in frames:
        image = cv2.imread(paths[f])
        truth, _ = cv2.findContours(masks[f], cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        cv2.drawContours(image, truth, -1, (0, 255, 0), 1)
        pts = np.round(tracked[f]).astype(np.int32)
        cv2.polylines(image, [pts], True, (0, 0, 255), 1)
        for i, p in enumerate(pts):
            cv2.circle(image, tuple(int(v) for v in p), 2, (0, 0, 255) if i else (255, 0, 0), -1)
        if args.crop:
            x, y, w, h = cv2.boundingRect(np.vstack([np.vstack(truth)[:, 0], pts]))
            m = 20
            image = image[max(0, y - m):y + h + m, max(0, x - m):x + w + m]
            image = cv2.resize(image, None, fx=1.5, fy=1.5, interpolation=cv2.INTER_NEAREST)
        cv2.putText(image, f"frame {f} F {per_frame.get(f, float('nan')):.3f}", (8, 20), cv2.FONT_HERSHEY_SIMPLEX,
                    0.6, (255, 255, 255), 2)
        path = out_dir / f"frame_{f:03d}.png"
        cv2.imwrite(str(path), image)
        print(f"{path}  F {per_frame.get(f, float('nan')):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
