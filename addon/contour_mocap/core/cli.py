"""Command line for batch work without Blender (docs/api.md, "Command line").

    python3 -m contour_mocap.core.cli track --video CLIP --contours IN.json --out OUT.json [--start F] [--end F]
    python3 -m contour_mocap.core.cli feature --video CLIP --frame F --out IMAGE.png [feature options]

Exit status: 0 done, 1 failed (the reason on stderr), 2 bad command line, 130 stopped by Ctrl-C (track: what
was tracked by then is written).
"""

import argparse
import os
import signal
import sys

from . import contour_file
from .native import native_module

DEFAULT_CACHE_MB = 256


class CliError(Exception):
    """A failure to report in one line, without a traceback."""


class TrackingStopped(Exception):
    """Tracking stopped by Ctrl-C, after the frames tracked by then were written."""


def _parser():
    parser = argparse.ArgumentParser(prog="python3 -m contour_mocap.core.cli",
                                     description="Contour Mocap batch tools: track contours, render feature images.")
    commands = parser.add_subparsers(dest="command", required=True)

    track = commands.add_parser("track", help="track every contour of a contour file through a clip")
    track.add_argument("--video", help="movie file, image folder or pattern like frames/%%05d.png "
                                       "(default: the contour file's video, relative to the file)")
    track.add_argument("--contours", required=True, help="input contour file (JSON)")
    track.add_argument("--out", required=True, help="output contour file; may be the input file")
    track.add_argument("--start", type=int, help="first frame (default: each contour's first key frame)")
    track.add_argument("--end", type=int, help="last frame, before --start to track backward (default: the clip's last)")
    track.add_argument("--contour", action="append", metavar="NAME", help="track only this contour (repeatable)")
    _add_cache_argument(track)

    feature = commands.add_parser("feature", help="write the feature image of one frame")
    feature.add_argument("--video", required=True, help="movie file, image folder or pattern like frames/%%05d.png")
    feature.add_argument("--frame", type=int, required=True, help="frame index, from 0")
    feature.add_argument("--out", required=True, help="image file to write (.png, .jpg, ...)")
    feature.add_argument("--channel", default="grey",
                         choices=["grey", "hue", "saturation", "value", "red", "green", "blue"])
    feature.add_argument("--normalize", action="store_true", help="stretch the frame's min..max to 0..1")
    feature.add_argument("--contrast", type=float, default=1.0, help="gain about mid-grey (default 1)")
    feature.add_argument("--brightness", type=float, default=0.0, help="offset, full-scale units (default 0)")
    feature.add_argument("--invert", action="store_true")
    feature.add_argument("--blur", type=float, default=0.0, metavar="SIGMA", help="Gaussian sigma in pixels")
    feature.add_argument("--edges", default="none", choices=["none", "gradient", "canny"])
    feature.add_argument("--canny-low", type=float, default=0.05, help="full-scale units per pixel")
    feature.add_argument("--canny-high", type=float, default=0.15, help="full-scale units per pixel")
    feature.add_argument("--gain", type=float, default=1.0,
                         help="scale the image before writing (gradient images are dim: try 2)")
    _add_cache_argument(feature)
    return parser


def _add_cache_argument(parser):
    parser.add_argument("--cache-mb", type=float, default=DEFAULT_CACHE_MB,
                        help=f"frame cache cap in MiB (default {DEFAULT_CACHE_MB})")


def _open_frames(cmocap, video, cache_mb):
    if cache_mb < 0:
        raise CliError("--cache-mb must be >= 0")
    return cmocap.VideoFrames(video, cache_bytes=int(cache_mb * (1 << 20)))


def _tracker_settings(cmocap, settings, where):
    """The contour's settings dict applied to the tracker's settings object, field by field (nested
    dicts set nested settings objects)."""
    if not settings:
        return None

    def apply(target, values, prefix):
        for name, value in values.items():
            if name.startswith("_") or not hasattr(target, name):
                raise CliError(f"{where}: unknown tracker setting {prefix}{name!r}")
            if isinstance(value, dict):
                inner = getattr(target, name)
                apply(inner, value, f"{prefix}{name}.")
                value = inner
            try:
                setattr(target, name, value)
            except (TypeError, ValueError) as error:
                raise CliError(f"{where}: tracker setting {prefix}{name} = {value!r}: {error}") from None

    result = cmocap.TrackSettings()
    apply(result, settings, "")
    return result


def _track_job(cmocap, frames, contour, start, end):
    """The track_contours entry of one contour (checked here so the error names the contour)."""
    where = f"contour {contour.name!r}"
    start = min(contour.keys) if start is None else start
    end = len(frames) - 1 if end is None else end
    for label, frame in (("start", start), ("end", end)):
        if not 0 <= frame < len(frames):
            raise CliError(f"{where}: {label} frame {frame} is outside the clip's frames 0..{len(frames) - 1}")
    points = contour.points_at(start)
    if points is None:
        raise CliError(f"{where}: no key or tracked contour at the start frame {start}")
    low, high = min(start, end), max(start, end)
    keys = {f: p for f, p in contour.keys.items() if low <= f <= high and f != start}
    return dict(points=points, start_frame=start, end_frame=end, keys=keys, closed=contour.closed,
                settings=_tracker_settings(cmocap, contour.settings, where))


def _link_followers(chosen, jobs):
    """Each job's follow as the index of the followed contour's job; a contour whose followed contour is not
    being tracked is tracked on its own (said on stderr)."""
    index = {c.name: i for i, c in enumerate(chosen)}
    for contour, job in zip(chosen, jobs):
        if contour.follow is None:
            continue
        if contour.follow in index:
            job["follow"] = index[contour.follow]
        else:
            print(f"{contour.name}: follows {contour.follow!r}, which is not being tracked: tracked on its own",
                  file=sys.stderr)


def _store(contour, job, result):
    """Stores the tracked frames (all of the job's range, or its first ones when tracking was stopped);
    returns how many there were and how many the range has."""
    tracked, confidence, outside = result[0], result[1], result[2]
    start, end = job["start_frame"], job["end_frame"]
    step = 1 if end >= start else -1
    order = range(start, end + step, step)
    if len(tracked) > len(order) or len(confidence) != len(tracked):
        raise CliError(f"contour {contour.name!r}: the tracker returned {len(tracked)} frames for a range of {len(order)}")
    for i, frame in zip(range(len(tracked)), order):
        flags = tuple(int(j) for j in outside[i].nonzero()[0])
        contour.tracked[frame] = contour_file.TrackedFrame(tracked[i], float(confidence[i]), flags)
    return len(tracked), len(order)


class _Progress:
    """The tracker's progress on stderr, every tenth of the work, and Ctrl-C as a request to stop after the
    frame being tracked (so that what was tracked is kept)."""

    def __init__(self):
        self.stopped = False
        self.shown = 0

    def __call__(self, done, total):
        tenth = 10 * done // max(total, 1)
        if tenth > self.shown:
            self.shown = tenth
            print(f"tracking: {10 * tenth} % ({done} of {total} contour-frames)", file=sys.stderr, flush=True)
        return not self.stopped

    def stop(self, *_):
        self.stopped = True


def _video_path(args, shot):
    if args.video:
        return args.video
    if not shot.video:
        raise CliError(f"{args.contours} names no video: give --video")
    return os.path.join(os.path.dirname(os.path.abspath(args.contours)), shot.video)


def run_track(args, cmocap):
    shot = contour_file.load(args.contours)
    chosen = shot.contours
    if args.contour:
        missing = sorted(set(args.contour) - {c.name for c in shot.contours})
        if missing:
            raise CliError(f"{args.contours} has no contour named {', '.join(missing)}")
        chosen = [c for c in shot.contours if c.name in args.contour]
    frames = _open_frames(cmocap, _video_path(args, shot), args.cache_mb)
    # All contours in one call: each frame is decoded and prepared once for all of them.
    jobs = [_track_job(cmocap, frames, contour, args.start, args.end) for contour in chosen]
    _link_followers(chosen, jobs)
    # (Each job was checked above, naming its contour; the tracker's own checks name it by its place.)
    progress = _Progress()
    interrupt = signal.signal(signal.SIGINT, progress.stop)  # the command line runs in the main thread
    unread = None  # a frame that could not be read while tracking: what was tracked is written first
    try:
        results = cmocap.track_contours(frames, jobs, progress=progress)
    except (IndexError, OSError) as error:
        if not hasattr(error, "results"):
            raise
        results, unread = error.results, error
    finally:
        signal.signal(signal.SIGINT, interrupt)
    for contour, job, result in zip(chosen, jobs, results):
        count, of = _store(contour, job, result)
        print(f"{contour.name}: tracked {count} frames" + (f" of {of}" if count < of else ""), file=sys.stderr)
    if shot.video is None and args.video:
        shot.video = args.video
    shot.frame_size = tuple(frames.frame_size)
    contour_file.save(shot, args.out)
    if unread is not None:
        raise CliError(f"{unread}; the frames tracked before it are written to {args.out}")
    if progress.stopped:
        raise TrackingStopped(f"the frames tracked by then are written to {args.out}")


def run_feature(args, cmocap):
    frames = _open_frames(cmocap, args.video, args.cache_mb)
    settings = cmocap.FeatureImageSettings(
        channel=args.channel, normalize=args.normalize, contrast=args.contrast, brightness=args.brightness,
        invert=args.invert, blur_sigma=args.blur, edges=args.edges, canny_low=args.canny_low,
        canny_high=args.canny_high)
    image = frames.feature(args.frame, settings)
    if args.gain != 1.0:
        image = image * args.gain
    cmocap.write_image(args.out, image.astype("float32"))


def main(argv=None):
    """Runs one command; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        cmocap = native_module()
        {"track": run_track, "feature": run_feature}[args.command](args, cmocap)
    except (CliError, OSError, ValueError, IndexError, TypeError, RuntimeError, KeyError) as error:
        message = error.args[0] if isinstance(error, KeyError) and error.args else error
        print(f"contour_mocap: {args.command}: {message}", file=sys.stderr)
        return 1
    except TrackingStopped as stopped:
        print(f"contour_mocap: {args.command}: stopped by Ctrl-C; {stopped}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print(f"contour_mocap: {args.command}: stopped by Ctrl-C", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
