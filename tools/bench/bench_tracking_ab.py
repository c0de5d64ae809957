#!/usr/bin/env python3
"""Two tracker settings timed against each other in one process, alternating: what a setting costs.

    /usr/bin/python3 tools/bench/bench_tracking_ab.py [--threads 1] [--rounds 10] [--frames 24] --b name=value [...]

The workload is bench_tracking_speed.py's (10 contours x 50 points on 1920x1080 frames, track_contours). A runs
the defaults, B the defaults with the --b overrides (bench_tracking_davis.py's name=value syntax); the two
alternate (ABBA...) so that the host's slow spells fall on both alike, which separate runs of the speed bench
cannot promise on a shared machine. Prints each side's fastest, quartile and median ms per frame and B / A.
"""
import argparse
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import bench_tracking_speed as speed  # noqa: E402  (puts build/addon on the path)
from bench_tracking_davis import make_settings  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--frames", type=int, default=24)
    ap.add_argument("--b", action="append", required=True, help="TrackSettings override of side B, name=value")
    args = ap.parse_args()
    from contour_mocap import cmocap
    frames, outline = speed.source_frames(args.frames, (1920, 1080))
    provider = cmocap.InMemoryFrames(frames)
    starts = speed.contours(outline, 10, 50)
    speed.use_cores(args.threads)
    settings = {"A": make_settings(cmocap, []), "B": make_settings(cmocap, args.b)}
    times = {"A": [], "B": []}
    for r in range(args.rounds):
        for side in ("A", "B") if r % 2 == 0 else ("B", "A"):
            times[side].append(1e3 * speed.track_seconds_per_frame(provider, starts, settings[side], args.frames))
    for side, t in times.items():
        t.sort()
        label = "defaults" if side == "A" else " ".join(args.b)
        print(f"{side} ({label}): fastest {t[0]:.2f}  quartile {t[len(t) // 4]:.2f}  median {statistics.median(t):.2f} ms/frame")
    print(f"B / A: fastest {times['B'][0] / times['A'][0]:.3f}, median "
          f"{statistics.median(times['B']) / statistics.median(times['A']):.3f} ({args.threads} thread(s), {args.rounds} rounds)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
