#!/usr/bin/env python3
"""Contour tracking speed: 10 contours x 50 points on 1920x1080 frames, side by side in one run with
OpenCV decoding the same frames from an H.264 file (made here with ffmpeg), and with scikit-image's
active_contour on the same contour and frame. Also how the cost grows with points and resolution.

    /usr/bin/python3 tools/bench/bench_tracking_speed.py [--frames 24] [--no-alone] [--pairs 7] [--set name=value ...]

The 10 contours (the outline scaled 0.6...1, all closed: the costliest kind) are tracked together with
cmocap.track_contours (per-frame work shared), on 1 and on 2 threads; the row "1 outline + 9 open" tracks
the outline and nine open pieces of it instead (the kind of contours the paper draws), and "1 outline + 9
following" the same with each piece following the outline (track_contours' "follow": the pieces take the
outline's motion instead of fitting their own, and run no snake, as docs/api.md advises for them); decoding
is measured under the same CPU affinity (1 or 2 cores) just before. --no-alone skips the slow reference of
one track_contour call per contour. The row "default, LK 21/30/400" is the default
with the LK settings used before (window 21 px, 30 iterations, 400 corners per contour), for comparison in
the same run; "growth at keys only" the default with grow_every_frame=False; "at 1920x1080" the default
tracked on the clip's own pixels (working_size=0). --set overrides TrackSettings fields of every mode (as in
bench_tracking_davis.py). Then decoding and the defaults (the ten outlines, the outline with nine open
pieces, and the same pieces following the outline) alternate --pairs times (each ratio from two runs a
second apart; the median is the figure to quote on a shared machine, where single runs move by 20-40 %),
with a check of how much of its second core the host gives before and after them.

Frames are real footage (DAVIS horsejump-high, upscaled) when ../shared is present, else synthetic texture.
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import cv2
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "build" / "addon"))
SHARED = next((d / "shared" for d in ROOT.parents if (d / "shared" / "eval").is_dir()), ROOT.parent / "shared")
from contour_mocap import cmocap  # noqa: E402
from bench_tracking_davis import make_settings  # noqa: E402


def source_frames(count, size):
    seq = SHARED / "data" / "davis" / "horsejump-high"
    if seq.is_dir():
        paths = sorted((seq / "frames").glob("*.jpg"))[:count]
        masks = sorted((seq / "masks").glob("*.png"))[:1]
        frames = [cv2.resize(cv2.imread(str(p)), size, interpolation=cv2.INTER_CUBIC) for p in paths]
        mask = cv2.resize((cv2.imread(str(masks[0]), 0) > 0).astype(np.uint8), size, interpolation=cv2.INTER_NEAREST)
        c, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        outline = max(c, key=cv2.contourArea)[:, 0, :].astype(np.float64)
        return frames, outline
    rng = np.random.default_rng(0)
    base = cv2.GaussianBlur(rng.integers(0, 255, (size[1], size[0], 3), dtype=np.uint8), (0, 0), 3)
    frames = [np.roll(base, 2 * t, axis=1) for t in range(count)]
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    outline = np.stack([size[0] / 2 + 150 * np.cos(t), size[1] / 2 + 100 * np.sin(t)], 1)
    return frames, outline


def ratios_text(ratios):
    return f"ratios {' '.join(f'{r:.2f}' for r in ratios)}, median {statistics.median(ratios):.2f}"


def encode_clip(frames, workdir):
    """The frames as an H.264 file (ffmpeg, libx264 defaults) in workdir."""
    h, w = frames[0].shape[:2]
    path = pathlib.Path(workdir) / "clip.mp4"
    enc = subprocess.Popen(["ffmpeg", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "bgr24", "-s",
                            f"{w}x{h}", "-r", "25", "-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p", str(path)],
                           stdin=subprocess.PIPE)
    for f in frames:
        enc.stdin.write(f.tobytes())
    enc.stdin.close()
    enc.wait()
    return path


def decode_seconds_per_frame(path):
    cap = cv2.VideoCapture(str(path), cv2.CAP_FFMPEG)
    n, t0 = 0, time.perf_counter()
    while True:
        ok, _ = cap.read()
        if not ok:
            break
        n += 1
    return (time.perf_counter() - t0) / max(n, 1), n


def contours(outline, count, points):
    base = cmocap.resample_contour(outline, points, closed=True)
    centre = base.mean(0)
    # Ten different contours: the outline scaled about its centre (parts of one animal in practice).
    return [centre + (base - centre) * (0.6 + 0.4 * k / max(count - 1, 1)) for k in range(count)]


def outline_and_pieces(outline, pieces, points, follow=False):
    """The outline as one closed contour and `pieces` open contours along it, `points` points each (the kind
    of contours the paper draws: an outline, and the edges of legs, back and neck); with `follow` the pieces
    follow the outline (contour 0)."""
    ring = cmocap.resample_contour(outline, pieces * points, closed=True)
    return [(cmocap.resample_contour(outline, points, closed=True), True, None)] + [
        (ring[k * points:(k + 1) * points], False, 0 if follow else None) for k in range(pieces)]


def track_seconds_per_frame(provider, starts, settings, frames, together=True, follower=None):
    """Seconds per frame tracking `starts` (closed contours, or (points, closed, follow) triples) over `frames`
    frames; the followers with the settings `follower`."""
    starts = [s if isinstance(s, tuple) else (s, True, None) for s in starts]
    t0 = time.perf_counter()
    if together:
        cmocap.track_contours(provider, [dict(points=p, start_frame=0, end_frame=frames - 1, closed=c, follow=f,
                                              settings=settings if f is None else follower) for p, c, f in starts])
    else:
        for p, c, _ in starts:
            cmocap.track_contour(provider, 0, p, frames - 1, closed=c, settings=settings)
    return (time.perf_counter() - t0) / (frames - 1)


def two_thread_gain(rounds=5):
    """How much faster a plain OpenCV job (a blur of a 4K frame) runs on 2 threads than on 1 right now: what
    this shared host is giving the second core (2.0: all of it)."""
    image = np.random.default_rng(0).integers(0, 255, (2160, 3840, 3), dtype=np.uint8)
    seconds = {}
    for threads in (1, 2, 1, 2):
        cv2.setNumThreads(threads)
        t0 = time.perf_counter()
        for _ in range(rounds):
            cv2.GaussianBlur(image, (0, 0), 3)
        seconds[threads] = min(seconds.get(threads, float("inf")), time.perf_counter() - t0)
    return seconds[1] / seconds[2]


ALL_CORES = sorted(os.sched_getaffinity(0))


def use_cores(count):
    """Limits this process to the first `count` of the cores it started with, and OpenCV to as many threads.
    Every thread of the process is limited (os.sched_setaffinity(0) alone limits only the calling thread, and
    threads started later, FFmpeg's decoder threads among them, inherit its cores: going from 1 core back to 2
    must widen the calling thread's set again, from the set the process started with)."""
    cores = set(ALL_CORES[:count])
    for thread in os.listdir("/proc/self/task"):
        try:
            os.sched_setaffinity(int(thread), cores)
        except OSError:  # the thread ended meanwhile
            pass
    cmocap.set_num_threads(count)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=24)
    ap.add_argument("--no-alone", action="store_true", help="skip tracking each contour with its own call")
    ap.add_argument("--pairs", type=int, default=7, help="alternating decode / default-tracking pairs per core count")
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    args = ap.parse_args()
    fast = make_settings(cmocap, args.set)
    fast.segment = False  # motion prediction + snake only (open contours always run this way)
    default = make_settings(cmocap, args.set)
    follower = make_settings(cmocap, ["snake=0"] + args.set)
    earlier = make_settings(cmocap, ["lk_window=21", "lk_iterations=30", "max_corners=400"] + args.set)
    keys_only = make_settings(cmocap, ["grow_every_frame=0"] + args.set)
    full_res = make_settings(cmocap, ["working_size=0"] + args.set)
    modes = (("default (segment)", default), ("default, LK 21/30/400", earlier),
             ("growth at keys only", keys_only), ("at 1920x1080 (no working size)", full_res),
             ("fast (no segment)", fast))

    frames, outline = source_frames(args.frames, (1920, 1080))
    provider = cmocap.InMemoryFrames(frames)
    starts = contours(outline, 10, 50)
    mixed = outline_and_pieces(outline, 9, 50)
    following = outline_and_pieces(outline, 9, 50, follow=True)
    cores = len(ALL_CORES)
    print(f"1920x1080, {args.frames} frames, 10 contours x 50 points, ms per frame (ratio to decoding)")
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        clip = encode_clip(frames, tmp)
        for threads in sorted({1, min(2, cores)}):
            use_cores(threads)
            decode, decoded = decode_seconds_per_frame(clip)
            print(f" {threads} thread(s): H.264 decode {1e3 * decode:.1f} ms/frame ({decoded} frames)")
            for name, s in modes:
                t = track_seconds_per_frame(provider, starts, s, args.frames)
                results[(name, threads)] = t
                print(f"  track_contours, {name:31s}: {1e3 * t:7.1f} ms/frame, ratio to decoding {t / decode:5.2f}")
            for name, starts_of in (("default, 1 outline + 9 open", mixed), ("default, 1 outline + 9 following", following)):
                t = track_seconds_per_frame(provider, starts_of, default, args.frames, follower=follower)
                print(f"  track_contours, {name:31s}: {1e3 * t:7.1f} ms/frame, ratio to decoding {t / decode:5.2f}")
            # The defaults against decoding in adjacent pairs: each ratio from two runs a second apart, so that
            # the host's slow spells (this machine is shared) fall on both sides of most of them.
            pair_sets = (("default", starts), ("1 outline + 9 open", mixed), ("1 outline + 9 following", following))
            decodes, tracks = [], {name: [] for name, _ in pair_sets}
            gain_before = two_thread_gain() if threads == 2 and args.pairs else None
            use_cores(threads)
            for _ in range(args.pairs):
                decodes.append(decode_seconds_per_frame(clip)[0])
                for name, starts_of in pair_sets:
                    tracks[name].append(track_seconds_per_frame(provider, starts_of, default, args.frames,
                                                                follower=follower))
            if gain_before is not None:
                print(f"  host check: a blur on 2 threads runs {gain_before:.2f}x / {two_thread_gain():.2f}x as fast as "
                      "on 1 before / after the pairs (2.00: the host gives both cores)")
                use_cores(threads)
            if decodes:
                print(f"  {len(decodes)} alternating pairs, median decode {1e3 * statistics.median(decodes):.1f} ms/frame")
                for name, times in tracks.items():
                    ratios = [t / d for t, d in zip(times, decodes)]
                    print(f"  {name} against decoding: {ratios_text(ratios)} "
                          f"(median track {1e3 * statistics.median(times):.1f} ms/frame)")
            if threads == 1 and not args.no_alone:
                for name, s in modes:
                    t = track_seconds_per_frame(provider, starts, s, args.frames, together=False)
                    print(f"  10 x track_contour, {name:14s}: {1e3 * t:7.1f} ms/frame, ratio to decoding {t / decode:5.2f}")
    use_cores(1)

    from skimage.segmentation import active_contour
    grey = cv2.cvtColor(frames[1], cv2.COLOR_BGR2GRAY).astype(float) / 255.0
    snake0 = starts[-1][:, ::-1]  # skimage wants (row, col)
    t0 = time.perf_counter()
    reps = 3
    for _ in range(reps):
        active_contour(cv2.GaussianBlur(grey, (0, 0), 1.5), snake0, alpha=0.015, beta=10, gamma=0.001)
    sk = (time.perf_counter() - t0) / reps
    print(f"skimage active_contour (1 thread): {1e3 * sk:.1f} ms per contour-frame")
    for (name, threads), t in results.items():
        print(f"  cmocap {name}, {threads} thread(s): {1e3 * t / 10:.2f} ms per contour-frame -> "
              f"{sk / (t / 10):.0f}x faster")

    print("scaling (1 thread; one contour, fast / default settings; and 10 contours fast; ms per frame):")
    for size in ((854, 480), (1920, 1080), (3840, 2160)):
        fr, ol = source_frames(8, size)
        prov = cmocap.InMemoryFrames(fr)
        for pts in (25, 50, 100, 200, 1000):
            start = contours(ol, 1, pts)
            tf = track_seconds_per_frame(prov, start, fast, 8)
            td = track_seconds_per_frame(prov, start, default, 8)
            t10 = track_seconds_per_frame(prov, contours(ol, 10, pts), fast, 8)
            print(f"  {size[0]}x{size[1]} {pts:4d} points: {1e3 * tf:6.1f} / {1e3 * td:6.1f}; 10 contours {1e3 * t10:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
