#!/usr/bin/env python3
"""Contour tracking accuracy on DAVIS horsejump-high with the shared scoring protocol.

Runs cmocap.track_contour and the protocol's reference baselines (copy, pyramidal LK) in the same run,
unassisted and assisted (key every 10 frames), prints a table and writes the per-frame F curve as a PNG.

    /usr/bin/python3 tools/bench/bench_tracking_davis.py [--sequence DIR] [--plot PNG] [--set name=value ...]
        [--variant reversed|every2|reversed-every2|every3|reversed-every3|every4|every5|pingpong] [--size WxH]
        [--perturb shake|flicker|darken|brighten|occlude|zoom|shrink|grey|blur|noise|roll|zoomin|desaturate|cast|pan|enter|closeup|herd]
        [--occluder-width SHARE] [--saturation SHARE]

--variant checks generalisation on the same footage played differently: backwards in time (other motion,
the object growing instead of shrinking) and/or every second to fifth frame (two to five times the motion
per step, a galloping animal); `pingpong` plays it forward and then back to frame 0 (99 frames: a longer clip,
where drift has twice the time to build up, ending where it began). The variant
is a temporary folder of links to the sequence's files, renumbered. --size resamples the frames (bicubic)
and masks (nearest) to another resolution, e.g. 1920x1080, to check that the tracker's results hold there
(the protocol's tolerance grows with the image diagonal).

--perturb checks robustness to what other footage has and this clip lacks: `shake` moves each frame (and
its mask) by a random offset of up to 2.5 % of the image width in x and y (a hand-held camera; seeded,
borders reflected), `flicker` scales each frame's brightness by a random gain in [0.8, 1.2] (exposure
flicker), `darken` / `brighten` by a gain going steadily from 1 at the first frame to 0.7 / 1.3 at the last
(a cloud, auto exposure; brightening clips), `occlude` passes a post in front: a dark bark-textured vertical
bar --occluder-width of the image width wide (default 0.05) crossing from left to right over the middle half
of the clip, removed from the masks where it hides the object (a tree or pole between camera and animal);
`zoom` magnifies the middle 70 % of every frame back to the frame's size (the subject 1.43x larger in pixels,
partly out of frame at times); `shrink` scales every frame to 60 % about its centre and fills the rest by
repeating the frame's border pixels (the subject 0.6x smaller in pixels); `grey` makes every frame grey
(three equal channels: black-and-white footage); `blur` blurs every frame along x over 9 px (motion blur);
`noise` adds Gaussian noise of 12 grey levels (a dim scene's sensor noise); `roll` rotates each frame about its
centre by an angle growing from 0 at the first frame to 20 degrees at the last (a camera rolling), `zoomin`
magnifies it about its centre by a factor growing from 1 to 1.5 (a camera zooming in, an animal coming closer;
the subject partly leaves the frame); `desaturate` keeps --saturation of each pixel's HSV saturation (default 0.3:
faded colours, between the clip as it is and `grey`); `cast` drifts the white balance warmer over the clip
(blue scaled from 1 at the first frame to 0.8 at the last, red from 1 to 1.2: auto white balance); `pan`
moves every frame left by 0.35 of the image width times sin(pi t) over the clip (t from 0 to 1; the right
border repeated), a camera panning ahead of the animal so that up to about a third of it leaves the frame at
the left and comes back; `enter` cuts away the left 29 % of every frame, so that the horse comes into the
frame across its left edge (at frame 0 its front third is in; by about frame 35 all of it), and `closeup`
magnifies the middle half of every frame 2x (the subject cut by the frame's edges through most of the clip);
`herd` puts a second horse and rider behind the tracked one (the clip's own played backwards, 0.8x about the
frame's centre, then 170 px right and 40 px up; hidden where the tracked one is in front; not in the masks):
a look-alike coming the other way, passing behind it.
Frames are rewritten as JPEG (quality 95).

--drawn-start K:PX (outside the protocol): frame 0's contour as an artist clicks it instead of the mask's exact
outline: K points evenly along the outline, each moved along its normal by a random amount within +-PX px
(seeded), resampled to the protocol's point count. Keys are the protocol's.

--keys-from-masks (a diagnostic, not the protocol): each assisted segment starts from the key frame's mask
outline (as frame 0's) instead of the protocol's snapped points, to measure how much of the assisted score
the keys themselves cost.

--set overrides TrackSettings fields (snake.name for SnakeSettings), e.g. --set segment=0 --set snake.iterations=5.
Skips (exit 0) when ../shared is absent.
"""
import argparse
import json
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
# ../shared from the project root; from a worktree (wt/NAME) it is one level further up.
SHARED = next((d / "shared" for d in ROOT.parents if (d / "shared" / "eval").is_dir()), ROOT.parent / "shared")
sys.path.insert(0, str(ROOT / "build" / "addon"))
from make_rendered_sequence import SUBJECTS, rendered_sequence  # noqa: E402


def overrides_only(doc):
    """The --set overrides of a DAVIS benchmark whose command line has only those (docstring `doc`), or None
    after saying so when ../shared's DAVIS clip is absent."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    args = ap.parse_args()
    if not (SHARED / "data" / "davis" / "horsejump-high").is_dir():
        print("skipped: ../shared (DAVIS data) is absent")
        return None
    return args.set


VARIANTS = ["reversed", "every2", "reversed-every2", "every3", "reversed-every3", "every4", "every5", "pingpong"]
PERTURBATIONS = ["shake", "flicker", "darken", "brighten", "occlude", "zoom", "shrink", "grey", "blur", "noise",
                 "roll", "zoomin", "desaturate", "cast", "pan", "enter", "closeup", "herd"]


def variant_sequence(seq_dir, variant, workdir):
    """A renumbered copy (symbolic links) of seq_dir's frames and masks in the order `variant` names."""
    seq = pathlib.Path(seq_dir)
    frames, masks = sorted((seq / "frames").glob("*.jpg")), sorted((seq / "masks").glob("*.png"))
    order = list(range(len(frames)))
    if variant.startswith("reversed"):
        order.reverse()
    if "every" in variant:
        order = order[::int(variant[-1])]
    if variant == "pingpong":  # forward, then back to the start: twice as long, the start's pose at the end
        order = order + order[-2::-1]
    out = pathlib.Path(workdir) / f"{seq.name}-{variant}"
    for sub, files in (("frames", frames), ("masks", masks)):
        (out / sub).mkdir(parents=True)
        for k, i in enumerate(order):
            (out / sub / f"{k:05d}{files[i].suffix}").symlink_to(files[i].resolve())
    return str(out)


def resized_sequence(seq_dir, size, workdir):
    """A copy of seq_dir with frames and masks resampled to `size` (width, height)."""
    import cv2
    seq = pathlib.Path(seq_dir)
    out = pathlib.Path(workdir) / f"{seq.name}-{size[0]}x{size[1]}"
    for sub, interpolation in (("frames", cv2.INTER_CUBIC), ("masks", cv2.INTER_NEAREST)):
        (out / sub).mkdir(parents=True)
        for f in sorted((seq / sub).glob("*")):
            cv2.imwrite(str(out / sub / f.name), cv2.resize(cv2.imread(str(f)), size, interpolation=interpolation),
                        [cv2.IMWRITE_JPEG_QUALITY, 95])
    return str(out)


def occluded(image, mask, k, count, share):
    """Frame k of `count` with a post passing in front: a dark textured vertical bar `share` of the image width
    wide, crossing it from left to right over the middle half of the clip (the mask loses what it hides)."""
    import cv2
    import numpy as np
    h, w = mask.shape
    first, last = count // 4, (3 * count) // 4
    if not first <= k <= last:
        return image, mask
    width = max(1, int(round(share * w)))
    left = int(round(-width + (w + width) * (k - first) / max(last - first, 1)))
    x0, x1 = max(0, left), min(w, left + width)
    if x1 <= x0:
        return image, mask
    # Bark: smooth random blotches, the same on every frame (the post moves, its texture with it).
    rng = np.random.default_rng(1000)
    bark = cv2.GaussianBlur(rng.normal(0, 1, (h, width)), (0, 0), 2.0)
    bark = 70 + 30 * bark / bark.std()
    bark = bark[:, x0 - left:x1 - left]
    image, mask = image.copy(), mask.copy()
    image[:, x0:x1] = np.clip(np.stack([bark * 0.8, bark * 0.9, bark], -1), 0, 255).astype(np.uint8)
    mask[:, x0:x1] = 0
    return image, mask


def perturbed_sequence(seq_dir, kind, workdir, seed=0, occluder=0.05, saturation=0.3):
    """A copy of seq_dir with every frame (and mask) perturbed by `kind` (see --perturb), reproducibly."""
    import cv2
    import numpy as np
    seq = pathlib.Path(seq_dir)
    out = pathlib.Path(workdir) / f"{seq.name}-{kind}"
    frames, masks = sorted((seq / "frames").glob("*.jpg")), sorted((seq / "masks").glob("*.png"))
    rng = np.random.default_rng(seed)
    (out / "frames").mkdir(parents=True)
    (out / "masks").mkdir(parents=True)
    for k, (f, m) in enumerate(zip(frames, masks)):
        image, mask = cv2.imread(str(f)), cv2.imread(str(m), cv2.IMREAD_GRAYSCALE)
        progress = k / max(len(frames) - 1, 1)  # 0 at the first frame, 1 at the last
        if kind == "shake" and k > 0:
            reach = 0.025 * image.shape[1]
            shift = np.float32([[1, 0, rng.uniform(-reach, reach)], [0, 1, rng.uniform(-reach, reach)]])
            size = (image.shape[1], image.shape[0])
            image = cv2.warpAffine(image, shift, size, flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
            mask = cv2.warpAffine(mask, shift, size, flags=cv2.INTER_NEAREST, borderValue=0)
        elif kind == "flicker" and k > 0:
            image = cv2.convertScaleAbs(image, alpha=rng.uniform(0.8, 1.2))
        elif kind in ("darken", "brighten"):
            end = 0.7 if kind == "darken" else 1.3
            image = cv2.convertScaleAbs(image, alpha=1.0 + (end - 1.0) * progress)
        elif kind == "occlude":
            image, mask = occluded(image, mask, k, len(frames), occluder)
        elif kind == "zoom":
            # The middle 70 % of the frame magnified back to the frame's size: the subject 1.43x larger.
            h, w = mask.shape
            box = (slice(int(0.15 * h), int(0.85 * h)), slice(int(0.15 * w), int(0.85 * w)))
            image = cv2.resize(image[box], (w, h), interpolation=cv2.INTER_CUBIC)
            mask = cv2.resize(mask[box], (w, h), interpolation=cv2.INTER_NEAREST)
        elif kind == "closeup":
            # The middle half of the frame magnified back to the frame's size: the subject 2x larger, cut by the
            # frame's edges through most of the clip.
            h, w = mask.shape
            box = (slice(h // 4, h - h // 4), slice(w // 4, w - w // 4))
            image = cv2.resize(image[box], (w, h), interpolation=cv2.INTER_CUBIC)
            mask = cv2.resize(mask[box], (w, h), interpolation=cv2.INTER_NEAREST)
        elif kind == "herd":
            # A second horse behind this one (the clip's horse and rider played backwards, 0.8x about the frame's
            # centre, then 170 px right and 40 px up), hidden where this one is in front: a look-alike coming
            # the other way, passing behind it.
            j = len(frames) - 1 - k
            other, other_mask = cv2.imread(str(frames[j])), cv2.imread(str(masks[j]), cv2.IMREAD_GRAYSCALE)
            h, w = mask.shape
            place = np.float32([[0.8, 0, 0.1 * w + 170], [0, 0.8, 0.1 * h - 40]])
            other = cv2.warpAffine(other, place, (w, h), flags=cv2.INTER_AREA)
            alpha = cv2.warpAffine((other_mask > 0).astype(np.float32), place, (w, h)) * (mask == 0)
            image = (image * (1 - alpha[..., None]) + other * alpha[..., None]).astype(np.uint8)
        elif kind == "enter":
            # The frame's left 29 % cut away: at frame 0 the front third of the horse is in the frame, and it
            # comes in across the left edge until about frame 35.
            cut = int(0.29 * mask.shape[1])
            image, mask = image[:, cut:].copy(), mask[:, cut:].copy()
        elif kind == "shrink":
            # The frame scaled to 60 % about its centre, the rest filled by repeating its border pixels: the
            # subject 0.6x smaller in pixels, its motion too (the horse never touches the border).
            h, w = mask.shape
            sw, sh = int(round(0.6 * w)), int(round(0.6 * h))
            x0, y0 = (w - sw) // 2, (h - sh) // 2
            pads = (y0, h - sh - y0, x0, w - sw - x0)
            image = cv2.copyMakeBorder(cv2.resize(image, (sw, sh), interpolation=cv2.INTER_AREA), *pads,
                                       cv2.BORDER_REPLICATE)
            mask = cv2.copyMakeBorder(cv2.resize(mask, (sw, sh), interpolation=cv2.INTER_NEAREST), *pads,
                                      cv2.BORDER_CONSTANT, value=0)
        elif kind in ("roll", "zoomin"):
            # The camera rolling (0 to 20 degrees about the frame's centre) or zooming in (1x to 1.5x) over the
            # clip: the motion changes steadily, not once (borders reflected; the mask's cut off where it leaves).
            h, w = mask.shape
            warp = cv2.getRotationMatrix2D((0.5 * (w - 1), 0.5 * (h - 1)), 20.0 * progress if kind == "roll" else 0.0,
                                           1.0 if kind == "roll" else 1.0 + 0.5 * progress)
            image = cv2.warpAffine(image, warp, (w, h), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT)
            mask = cv2.warpAffine(mask, warp, (w, h), flags=cv2.INTER_NEAREST, borderValue=0)
        elif kind == "pan":
            h, w = mask.shape
            shift = np.float32([[1, 0, -0.35 * w * np.sin(np.pi * progress)], [0, 1, 0]])
            image = cv2.warpAffine(image, shift, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            mask = cv2.warpAffine(mask, shift, (w, h), flags=cv2.INTER_NEAREST, borderValue=0)
        elif kind == "cast":  # white balance drifting warmer over the clip: blue x1 -> 0.8, red x1 -> 1.2
            image = np.clip(image * np.array([1.0 - 0.2 * progress, 1.0, 1.0 + 0.2 * progress]), 0, 255).astype(np.uint8)
        elif kind == "desaturate":  # faded colours (dusk, haze, old film): saturation scaled by `saturation`
            hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV).astype(np.float32)
            hsv[:, :, 1] *= saturation
            image = cv2.cvtColor(hsv.astype(np.uint8), cv2.COLOR_HSV2BGR)
        elif kind == "grey":  # black-and-white footage: three equal channels
            image = cv2.cvtColor(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), cv2.COLOR_GRAY2BGR)
        elif kind == "blur":  # a horizontal motion blur 9 px long (a panning camera, a slow shutter)
            image = cv2.blur(image, (9, 1))
        elif kind == "noise":  # sensor noise of a dim scene: Gaussian, 12 grey levels
            image = np.clip(image + rng.normal(0.0, 12.0, image.shape), 0, 255).astype(np.uint8)
        cv2.imwrite(str(out / "frames" / f.name), image, [cv2.IMWRITE_JPEG_QUALITY, 95])
        cv2.imwrite(str(out / "masks" / m.name), mask)
    return str(out)


def make_settings(cmocap, overrides):
    settings = cmocap.TrackSettings()
    for item in overrides:
        name, value = item.split("=", 1)
        target = settings
        if name.startswith("snake."):
            target, name = settings.snake_settings, name[len("snake."):]
        current = getattr(target, name)
        parsed = type(current)(float(value)) if not isinstance(current, bool) else value.lower() in ("1", "true", "yes")
        setattr(target, name, parsed)
        if target is not settings:
            snake = settings.snake_settings
            setattr(snake, name, parsed)
            settings.snake_settings = snake
    return settings


def drawn_contour(cmocap, points, clicks, px, seed=1):
    """`points` (closed) as an artist clicks them: `clicks` points evenly along them, each moved along its
    normal by a uniform random amount within +-px, resampled back to as many points as given."""
    import numpy as np
    exact = cmocap.resample_contour(np.asarray(points, np.float64), clicks, closed=True)
    tangent = np.roll(exact, -1, 0) - np.roll(exact, 1, 0)
    normal = np.stack([tangent[:, 1], -tangent[:, 0]], 1) / np.linalg.norm(tangent, axis=1, keepdims=True)
    moved = exact + np.random.default_rng(seed).uniform(-px, px, clicks)[:, None] * normal
    return cmocap.resample_contour(moved, len(points), closed=True).astype(np.float32)


def cmocap_tracker(cmocap, settings, confidences, key_outlines=None, drawn=None):
    """The protocol's track_segment for cmocap; with key_outlines(frame, n), a segment starting at a later
    frame starts from the n points it returns (that frame's mask outline) instead of the given points; with
    drawn = (clicks, px), frame 0's points are replaced by drawn_contour's."""
    import cv2
    cache = {}

    def track_segment(frame_paths, start, end, points):
        if key_outlines is not None and start > 0:
            points = key_outlines(start, len(points))
        if drawn is not None and start == 0:
            points = drawn_contour(cmocap, points, *drawn)
        key = tuple(frame_paths)
        if key not in cache:
            cache.clear()
            cache[key] = cmocap.InMemoryFrames([cv2.imread(p) for p in frame_paths])
        pts, conf, _ = cmocap.track_contour(cache[key], start, points.astype("float64"), end, closed=True,
                                            settings=settings)
        for k, f in enumerate(range(start + 1, end + 1)):
            confidences[f] = float(conf[k + 1])
        return pts[1:]
    return track_segment


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sequence", default=str(SHARED / "data" / "davis" / "horsejump-high"))
    ap.add_argument("--rendered", choices=SUBJECTS,
                    help="a rendered subject instead of --sequence (make_rendered_sequence.py; rendered once)")
    ap.add_argument("--plot", default=str(ROOT / "docs" / "images" / "tracking_davis_f.png"))
    ap.add_argument("--json", help="write the full results here")
    ap.add_argument("--no-baselines", action="store_true")
    ap.add_argument("--variant", choices=VARIANTS)
    ap.add_argument("--size", help="resample the sequence to WxH first, e.g. 1920x1080")
    ap.add_argument("--perturb", choices=PERTURBATIONS,
                    help="perturb every frame (see above)")
    ap.add_argument("--occluder-width", type=float, default=0.05,
                    help="--perturb occlude: the post's width as a share of the image width")
    ap.add_argument("--saturation", type=float, default=0.3,
                    help="--perturb desaturate: the share of each pixel's saturation kept")
    ap.add_argument("--set", action="append", default=[], help="TrackSettings override name=value")
    ap.add_argument("--points", type=int, default=200,
                    help="the protocol's contour points (its n; 50 is the speed bench's contours)")
    ap.add_argument("--drawn-start", metavar="K:PX", help="frame 0's contour clicked at K points, each off by up to PX px")
    ap.add_argument("--keys-from-masks", action="store_true",
                    help="diagnostic: start assisted segments from the key's mask outline, not the snapped points")
    args = ap.parse_args()
    if not (SHARED / "eval" / "contour_protocol.py").exists() or not pathlib.Path(args.sequence).is_dir():
        print("skipped: ../shared (protocol and DAVIS data) is absent")
        return 0
    workdir = tempfile.TemporaryDirectory()
    if args.rendered:
        args.sequence = rendered_sequence(args.rendered)
    if args.variant:
        args.sequence = variant_sequence(args.sequence, args.variant, workdir.name)
    if args.size:
        args.sequence = resized_sequence(args.sequence, tuple(int(v) for v in args.size.split("x")), workdir.name)
    if args.perturb:
        args.sequence = perturbed_sequence(args.sequence, args.perturb, workdir.name, occluder=args.occluder_width,
                                           saturation=args.saturation)
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    import numpy as np
    from contour_mocap import cmocap

    settings = make_settings(cmocap, args.set)
    key_outlines = None
    if args.keys_from_masks:
        _, masks = cp.load_sequence(args.sequence)

        def key_outlines(frame, n):
            return cp.initial_contour(masks[frame], n)
    drawn = None
    if args.drawn_start:
        try:
            clicks, px = args.drawn_start.split(":")
            drawn = (int(clicks), float(px))
        except ValueError:
            ap.error(f"--drawn-start wants K:PX (e.g. 20:8), got {args.drawn_start!r}")
    trackers = {"cmocap": None}
    if not args.no_baselines:
        trackers.update({"copy": cp._baseline("copy"), "lk": cp._baseline("lk")})
    results, conf = {}, {}
    for name in trackers:
        for keys in (0, 10):
            c = {}
            fn = cmocap_tracker(cmocap, settings, c, key_outlines, drawn) if name == "cmocap" else trackers[name]
            t0 = time.perf_counter()
            r = cp.run(fn, args.sequence, key_every=keys, n=args.points)
            r["seconds"] = time.perf_counter() - t0
            results[(name, keys)] = r
            conf[(name, keys)] = c
    print(f"{'tracker':8s} {'mode':10s} {'mean F':>7s} {'min F':>6s} {'mean px':>8s} {'s':>6s}")
    for (name, keys), r in results.items():
        mode = "assisted" if keys else "unassist."
        print(f"{name:8s} {mode:10s} {r['mean_F']:7.3f} {r['min_F']:6.3f} {r['mean_px']:8.2f} {r['seconds']:6.1f}")
    for keys in (0, 10):
        r, c = results[("cmocap", keys)], conf[("cmocap", keys)]
        frames = sorted(r["per_frame"], key=int)
        f = np.array([r["per_frame"][k]["F"] for k in frames])
        cf = np.array([c[int(k)] for k in frames])
        if f.std() > 0 and cf.std() > 0:
            low = f < 0.7
            print(f"confidence vs F correlation ({'assisted' if keys else 'unassisted'}): {np.corrcoef(f, cf)[0, 1]:.2f}; "
                  f"mean confidence {cf.mean():.2f}, at the {int(low.sum())} frames with F<0.7: "
                  f"{cf[low].mean() if low.any() else float('nan'):.2f}, at the others {cf[~low].mean():.2f}")
    if args.json:
        for (name, keys), c in conf.items():  # the tracker's confidence beside each frame's score
            for frame, entry in results[(name, keys)]["per_frame"].items():
                if int(frame) in c:
                    entry["confidence"] = c[int(frame)]
        with open(args.json, "w") as fh:
            json.dump({f"{n}/{k}": r for (n, k), r in results.items()}, fh, indent=1)
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
        for ax, keys in zip(axes, (0, 10)):
            for (name, k), r in results.items():
                if k != keys:
                    continue
                frames = sorted(r["per_frame"], key=int)
                ax.plot([int(x) for x in frames], [r["per_frame"][x]["F"] for x in frames], ".-",
                        label=f"{name} (mean {r['mean_F']:.2f})")
            if ("cmocap", keys) in conf:
                c = conf[("cmocap", keys)]
                ax.plot(sorted(c), [c[x] for x in sorted(c)], ":", color="grey", label="cmocap confidence")
            ax.axhline(0.6, color="red", lw=0.5)
            ax.set_title(f"{pathlib.Path(args.sequence).name}: {'assisted, key every 10' if keys else 'unassisted'}")
            ax.set_xlabel("frame")
            ax.set_ylim(0, 1.02)
            ax.legend(loc="lower left", fontsize=8)
        axes[0].set_ylabel("boundary F")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=80)
        print(f"plot: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
