"""The JSON contour file (docs/formats.md, "Contour file"): every contour of a shot with its key frames
and tracked frames. Pure Python and numpy, so the command line, the tests and Blender share it.

Reading validates everything and raises ValueError naming the place of the problem; writing validates
first and replaces the file atomically, so bad data never leaves a half-written file behind.
"""

import json
import math
import os
import tempfile
from dataclasses import dataclass, field

import numpy as np

FORMAT = "contour-mocap-contours"
VERSION = 1


@dataclass(eq=False)
class TrackedFrame:
    """The tracker's contour at one frame: points (N, 2) in pixels, confidence in [0, 1] (low means
    tracking probably failed there), and the indices of points that left the image."""

    points: np.ndarray
    confidence: float
    outside: tuple = ()


@dataclass(eq=False)
class Contour:
    """One tracked feature. keys: {frame: (N, 2) points} drawn or corrected by the user; tracked:
    {frame: TrackedFrame}. settings is the tracker's settings as a plain dict, kept as it is. follow: the
    name of the contour whose motion carries this one while both are tracked (a piece of an outline
    following the whole outline), or None."""

    name: str
    closed: bool = True
    settings: dict = field(default_factory=dict)
    keys: dict = field(default_factory=dict)
    tracked: dict = field(default_factory=dict)
    follow: str = None

    @property
    def point_count(self):
        return len(next(iter(self.keys.values())))

    def points_at(self, frame):
        """The key contour at `frame`, else the tracked one, else None."""
        if frame in self.keys:
            return self.keys[frame]
        tracked = self.tracked.get(frame)
        return None if tracked is None else tracked.points


@dataclass(eq=False)
class ContourFile:
    """All contours of one clip. video: the clip's path as the user gave it (or None); frame_size:
    (width, height) in pixels (or None)."""

    contours: list = field(default_factory=list)
    video: str = None
    frame_size: tuple = None

    def contour(self, name):
        for contour in self.contours:
            if contour.name == name:
                return contour
        raise KeyError(f"no contour named {name!r}; the file has {[c.name for c in self.contours]}")


# ---- reading -------------------------------------------------------------------------------------


def _fail(where, problem):
    raise ValueError(f"{where}: {problem}")


def _is_int(value):
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_fields(data, where, required, optional=()):
    if not isinstance(data, dict):
        _fail(where, f"must be a JSON object, got {type(data).__name__}")
    missing = [name for name in required if name not in data]
    if missing:
        _fail(where, f"missing field(s) {', '.join(missing)}")
    unknown = sorted(set(data) - set(required) - set(optional))
    if unknown:
        _fail(where, f"unknown field(s) {', '.join(unknown)}")


def _frame(value, where):
    if not _is_int(value) or value < 0:
        _fail(where, f"frame must be an integer >= 0, got {value!r}")
    return value


def _points(value, where, closed):
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)):
        _fail(where, f"points must be a list of [x, y] pairs, got {type(value).__name__}")
    for i, point in enumerate(value):
        if not isinstance(point, (list, tuple)) or len(point) != 2 or not all(_is_number(c) for c in point):
            _fail(where, f"point {i} must be [x, y] with two numbers, got {point!r}")
        if not all(math.isfinite(c) for c in point):
            _fail(where, f"point {i} is not finite: {point!r}")
    minimum = 3 if closed else 2
    if len(value) < minimum:
        kind = "a closed" if closed else "an open"
        _fail(where, f"{kind} contour needs at least {minimum} points, got {len(value)}")
    return np.array(value, dtype=np.float64).reshape(len(value), 2)


def _confidence(value, where):
    if not _is_number(value) or not math.isfinite(value) or not 0.0 <= value <= 1.0:
        _fail(where, f"confidence must be a number in [0, 1], got {value!r}")
    return float(value)


def _outside(value, where, count):
    if not isinstance(value, (list, tuple)) or not all(_is_int(i) and 0 <= i < count for i in value):
        _fail(where, f"outside must be a list of point indices in 0..{count - 1}, got {value!r}")
    return tuple(value)


def _contour_from_dict(data, where):
    _check_fields(data, where, ("name", "closed", "keys"), ("settings", "tracked", "follow"))
    name = data["name"]
    if not isinstance(name, str) or not name.strip():
        _fail(where, f"name must be a non-empty string, got {name!r}")
    where = f"{where} {name!r}"
    closed = data["closed"]
    if not isinstance(closed, bool):
        _fail(where, f"closed must be true or false, got {closed!r}")
    settings = data.get("settings", {})
    if not isinstance(settings, dict):
        _fail(where, f"settings must be a JSON object, got {type(settings).__name__}")
    follow = data.get("follow")
    if follow is not None and (not isinstance(follow, str) or not follow.strip()):
        _fail(where, f"follow must be the name of another contour, got {follow!r}")
    contour = Contour(name, closed, settings, follow=follow)
    for section in ("keys", "tracked"):
        entries = data.get(section, [])
        if not isinstance(entries, list):
            _fail(where, f"{section} must be a list, got {type(entries).__name__}")
        for i, entry in enumerate(entries):
            here = f"{where} {section}[{i}]"
            if section == "keys":
                _check_fields(entry, here, ("frame", "points"))
            else:
                _check_fields(entry, here, ("frame", "points", "confidence"), ("outside",))
            frame = _frame(entry["frame"], here)
            here = f"{here} (frame {frame})"
            target = contour.keys if section == "keys" else contour.tracked
            if frame in target:
                _fail(here, f"frame {frame} appears twice in {section}")
            points = _points(entry["points"], here, closed)
            if section == "keys":
                target[frame] = points
            else:
                outside = _outside(entry.get("outside", []), here, len(points))
                target[frame] = TrackedFrame(points, _confidence(entry["confidence"], here), outside)
    if not contour.keys:
        _fail(where, "needs at least one key frame")
    _check_sizes(contour, where)
    return contour


def _check_sizes(contour, where):
    first = min(contour.keys)
    count = len(contour.keys[first])
    for section, entries in (("keys", contour.keys), ("tracked", contour.tracked)):
        for frame, entry in entries.items():
            points = entry if section == "keys" else entry.points
            if len(points) != count:
                _fail(where, f"{section} frame {frame} has {len(points)} points but key frame {first} has {count}: "
                             "every frame of a contour needs the same number of points")


def from_dict(data):
    """A ContourFile from parsed JSON; ValueError naming the problem."""
    _check_fields(data, "contour file", ("format", "version", "contours"), ("video", "frame_size"))
    if data["format"] != FORMAT:
        _fail("contour file", f"format must be {FORMAT!r}, got {data['format']!r}")
    if not _is_int(data["version"]) or data["version"] < 1:
        _fail("contour file", f"version must be a positive integer, got {data['version']!r}")
    if data["version"] > VERSION:
        _fail("contour file", f"version {data['version']} is newer than this reader (version {VERSION})")
    video = data.get("video")
    if video is not None and not isinstance(video, str):
        _fail("contour file", f"video must be a string path, got {video!r}")
    size = data.get("frame_size")
    if size is not None:
        if not isinstance(size, list) or len(size) != 2 or not all(_is_int(v) and v > 0 for v in size):
            _fail("contour file", f"frame_size must be [width, height] in pixels, got {size!r}")
        size = tuple(size)
    if not isinstance(data["contours"], list):
        _fail("contour file", "contours must be a list")
    contours = [_contour_from_dict(c, f"contours[{i}]") for i, c in enumerate(data["contours"])]
    names = [c.name for c in contours]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        _fail("contour file", f"contour names must be unique, repeated: {', '.join(duplicates)}")
    _check_follows(contours)
    return ContourFile(contours, video, size)


def _check_follows(contours):
    """Each follow names another contour of the file, and that one follows none."""
    by_name = {c.name: c for c in contours}
    for i, c in enumerate(contours):
        if c.follow is None:
            continue
        where = f"contours[{i}] {c.name!r}"
        if c.follow == c.name:
            _fail(where, "follows itself")
        if c.follow not in by_name:
            _fail(where, f"follows {c.follow!r}, which is not a contour of this file")
        if by_name[c.follow].follow is not None:
            _fail(where, f"follows {c.follow!r}, which itself follows {by_name[c.follow].follow!r}: "
                         "a followed contour must be tracked on its own")


def load(path):
    """Read and validate a contour file. OSError when it cannot be read, ValueError when it is not a
    valid contour file (the message names the file and the place)."""
    with open(path, encoding="utf-8") as stream:
        text = stream.read()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f"{path}: not JSON: {error}") from None
    try:
        return from_dict(data)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None


# ---- writing -------------------------------------------------------------------------------------


def _points_list(points):
    return [[float(x), float(y)] for x, y in np.asarray(points, dtype=np.float64).reshape(-1, 2)]


def to_dict(contour_file):
    """The JSON-ready dict of a ContourFile, frames in increasing order."""
    contours = []
    for c in contour_file.contours:
        tracked = []
        for frame in sorted(c.tracked):
            t = c.tracked[frame]
            entry = {"frame": int(frame), "points": _points_list(t.points), "confidence": float(t.confidence)}
            if len(t.outside):
                entry["outside"] = [int(i) for i in t.outside]
            tracked.append(entry)
        entry = {"name": c.name, "closed": bool(c.closed), "settings": c.settings}
        if c.follow is not None:
            entry["follow"] = c.follow
        entry["keys"] = [{"frame": int(f), "points": _points_list(c.keys[f])} for f in sorted(c.keys)]
        entry["tracked"] = tracked
        contours.append(entry)
    data = {"format": FORMAT, "version": VERSION}
    if contour_file.video is not None:
        data["video"] = contour_file.video
    if contour_file.frame_size is not None:
        data["frame_size"] = [int(v) for v in contour_file.frame_size]
    data["contours"] = contours
    return data


def save(contour_file, path):
    """Validate and write a contour file, replacing `path` atomically."""
    data = to_dict(contour_file)
    from_dict(json.loads(json.dumps(data)))  # the same checks as reading, so every saved file loads
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(prefix=".contours-", suffix=".json", dir=folder)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            json.dump(data, stream, indent=1)
            stream.write("\n")
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
