#!/usr/bin/env python3
"""How well the tracker's per-frame confidence flags the frames where tracking went wrong, on DAVIS
horsejump-high played in ways that make it fail at times (bench_tracking_davis.py's variants and
perturbations), unassisted and assisted.

    /usr/bin/python3 tools/bench/bench_tracking_confidence.py [--herd] [--set name=value ...]

For each run it prints the Spearman rank correlation of confidence and boundary F, then, pooled over all the
runs' frames (one threshold for every clip, as a user interface would flag), the correlation and the AUC of
the confidence for telling frames with F below 0.75 and below 0.65 from the rest: the chance that such a frame
has a lower confidence than a frame above it (0.5: no better than guessing, 1: every poor frame ranks below
every good one); and for a few thresholds, the share of frames a "check these frames" list below it would
hold, the share of the poor frames it would catch, and how many of those it holds are poor. --herd: the three
runs with a look-alike beside the horse (--perturb herd forward, reversed, every2) instead of the eight.
Skips (exit 0) when ../shared is absent.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_tracking_davis import SHARED  # noqa: E402

RUNS = {
    "forward": [],
    "reversed": ["--variant", "reversed"],
    "every2": ["--variant", "every2"],
    "every3": ["--variant", "every3"],
    "occluded (post 8 % wide)": ["--perturb", "occlude", "--occluder-width", "0.08"],
    "occluded, reversed": ["--perturb", "occlude", "--occluder-width", "0.08", "--variant", "reversed"],
    "zoom": ["--perturb", "zoom"],
    "brighten": ["--perturb", "brighten"],
}
HERD_RUNS = {
    "herd": ["--perturb", "herd"],
    "herd, reversed": ["--perturb", "herd", "--variant", "reversed"],
    "herd, every2": ["--perturb", "herd", "--variant", "every2"],
}


def auc(poor, score):
    """P(score of a poor frame < score of a good one), ties counting half."""
    a, b = score[poor], score[~poor]
    if not len(a) or not len(b):
        return float("nan")
    return float((a[:, None] < b[None]).mean() + 0.5 * (a[:, None] == b[None]).mean())


def spearman(x, y):
    rank = lambda v: np.argsort(np.argsort(v)).astype(float)  # noqa: E731
    return float(np.corrcoef(rank(x), rank(y))[0, 1])


def run(name, extra, sets, folder):
    out = pathlib.Path(folder) / f"{len(name)}-{abs(hash(name))}.json"
    cmd = [sys.executable, str(HERE / "bench_tracking_davis.py"), "--no-baselines", "--plot", "", "--json", str(out),
           *extra, *sum((["--set", s] for s in sets), [])]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return name, json.loads(out.read_text())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--herd", action="store_true", help="the three runs with a look-alike beside the horse instead")
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    args = ap.parse_args()
    if not (SHARED / "data" / "davis" / "horsejump-high").is_dir():
        print("skipped: ../shared (DAVIS data) is absent")
        return 0
    pooled_f, pooled_c = [], []
    runs = HERD_RUNS if args.herd else RUNS
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(2) as pool:
        results = list(pool.map(lambda item: run(*item, args.set, tmp), runs.items()))
    print(f"{'run':26s} {'mode':10s} {'mean F':>6s} {'min F':>6s} {'F<0.75':>6s} {'Spearman':>8s}")
    for name, result in results:
        for mode, label in (("cmocap/0", "unassist."), ("cmocap/10", "assisted")):
            frames = result[mode]["per_frame"].values()
            f = np.array([v["F"] for v in frames])
            c = np.array([v["confidence"] for v in frames])
            pooled_f.append(f), pooled_c.append(c)
            print(f"{name:26s} {label:10s} {f.mean():6.3f} {f.min():6.3f} {int((f < 0.75).sum()):6d} {spearman(f, c):8.2f}")
    f, c = np.concatenate(pooled_f), np.concatenate(pooled_c)
    print(f"pooled over {len(f)} frames: Spearman {spearman(f, c):.2f}; AUC for F < 0.75 ({int((f < 0.75).sum())} "
          f"frames) {auc(f < 0.75, c):.2f}, for F < 0.65 ({int((f < 0.65).sum())} frames) {auc(f < 0.65, c):.2f}")
    for threshold in (0.5, 0.55, 0.6):
        listed = c < threshold
        held_poor = (f[listed] < 0.75).mean() if listed.any() else float("nan")
        print(f"below {threshold:.2f}: lists {listed.mean():.0%} of the frames, catches {listed[f < 0.65].mean():.0%} "
              f"of those with F < 0.65 and {listed[f < 0.75].mean():.0%} with F < 0.75; {held_poor:.0%} of the listed "
              "have F < 0.75")
    return 0


if __name__ == "__main__":
    sys.exit(main())
