#!/usr/bin/env python3
"""Tracking between two keys on DAVIS horsejump-high: a key every 10 frames, each made as the shared protocol's
assisted mode makes it (the contour tracked from the key before, every point snapped onto the mask's boundary),
then the whole range tracked once with all the keys, as the add-on does when the user has keyed both ends.

    /usr/bin/python3 tools/bench/bench_tracking_keys.py [--set name=value ...]

Three ways in the same run, on the same keys, scored with the protocol's boundary F on the frames that are not
keys: only forward from each key (the protocol's assisted figure); the point-by-point average of tracking
forward from the earlier key and back from the later one, weighted by closeness in time (what track_contour
did before; computed here from two one-sided trackings); and cmocap.track_contour with the keys (tracked back
from the later key, then forward drawn towards it). "Jerk" is the mean length of the points' second
difference over frames, px (lower is smoother; the horse's own motion sets most of it). Orderings and
perturbations as in bench_tracking_davis.py. Skips (exit 0) when ../shared is absent.
"""
import pathlib
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import cv2
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_tracking_davis import SHARED, make_settings, overrides_only, perturbed_sequence, variant_sequence  # noqa: E402

KEY_EVERY = 10
RUNS = {
    "forward": {},
    "reversed": {"variant": "reversed"},
    "every2": {"variant": "every2"},
    "reversed-every2": {"variant": "reversed-every2"},
    "every3": {"variant": "every3"},
    "occluded (post 8 % wide)": {"perturb": "occlude"},
    "occluded, reversed": {"variant": "reversed", "perturb": "occlude"},
    "zoom": {"perturb": "zoom"},
    "brighten": {"perturb": "brighten"},
}


def sequence(run, workdir):
    seq = str(SHARED / "data" / "davis" / "horsejump-high")
    if "variant" in run:
        seq = variant_sequence(seq, run["variant"], workdir)
    if "perturb" in run:
        seq = perturbed_sequence(seq, run["perturb"], workdir, occluder=0.08)
    return seq


def compare(cmocap, cp, settings, seq):
    paths, masks = cp.load_sequence(seq)
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths])
    last = len(paths) - 1
    keys, starts, one_sided = {}, {0: cp.initial_contour(masks[0]).astype(np.float64)}, {}
    for a in range(0, last, KEY_EVERY):
        b = min(a + KEY_EVERY, last)
        run, _, _ = cmocap.track_contour(frames, a, starts[a], b, settings=settings)
        one_sided.update({a + k: run[k] for k in range(1, b - a + 1)})
        if b % KEY_EVERY == 0:
            keys[b] = starts[b] = cp.snap(run[-1], masks[b]).astype(np.float64)
    bounds = [0] + sorted(keys) + ([last] if last not in keys else [])
    averaged = dict(one_sided)
    for a, b in zip(bounds[:-1], bounds[1:]):
        if b not in keys:
            continue
        back, _, _ = cmocap.track_contour(frames, b, keys[b], a, settings=settings)
        for f in range(a + 1, b):
            w = (f - a) / (b - a)
            averaged[f] = (1 - w) * one_sided[f] + w * back[b - f]
    both, _, _ = cmocap.track_contour(frames, 0, starts[0], last, keys=keys, settings=settings)
    out = {}
    for name, at in (("forward from each key", one_sided), ("average of both ways", averaged),
                     ("track_contour with keys", {f: both[f] for f in range(1, last + 1)})):
        scores = [cp.score_frame(at[f], masks[f])[0] for f in range(1, last + 1) if f not in keys]
        contour = [starts[0]] + [keys.get(f, at[f]) for f in range(1, last + 1)]
        jerk = np.mean([np.linalg.norm(contour[f + 1] - 2 * contour[f] + contour[f - 1], axis=1).mean()
                        for f in range(1, last)])
        out[name] = (float(np.mean(scores)), float(np.min(scores)), float(jerk))
    return out


def main():
    overrides = overrides_only(__doc__)
    if overrides is None:
        return 0
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    from contour_mocap import cmocap
    settings = make_settings(cmocap, overrides)
    with tempfile.TemporaryDirectory() as tmp:
        seqs = {name: sequence(run, str(pathlib.Path(tmp) / str(k))) for k, (name, run) in enumerate(RUNS.items())}
        with ThreadPoolExecutor(2) as pool:  # the tracking releases the GIL
            results = dict(zip(seqs, pool.map(lambda s: compare(cmocap, cp, settings, s), seqs.values())))
    ways = list(next(iter(results.values())))
    print("mean F (lowest frame) jerk px, frames between keys every 10; " + " | ".join(ways))
    for name, r in results.items():
        print(f"{name:26s} " + " | ".join(f"{r[w][0]:.3f} ({r[w][1]:.3f}) {r[w][2]:5.2f}" for w in ways))
    for w in ways:
        print(f"mean of the {len(results)} runs, {w}: F {np.mean([r[w][0] for r in results.values()]):.3f}, "
              f"jerk {np.mean([r[w][2] for r in results.values()]):.2f} px")
    return 0


if __name__ == "__main__":
    sys.exit(main())
