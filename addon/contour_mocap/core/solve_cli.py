"""Command-line front end of the kinematic solve: reads a solve job file (docs/api.md, "Solve job file"),
anchors its contours in the anchor frames, solves the clip and writes a poses file.

    python3 -m contour_mocap.core.solve_cli JOB.json --out OUT.poses.json [--method least_squares|pull|interpolation]
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

from . import poses_file

JOB_FORMAT = "contour-mocap-solve-job"
_JOB_KEYS = {"format", "version", "rig", "camera", "key_poses", "first_frame", "contours", "settings"}
_CAMERA_KEYS = {"projection", "focal_length_mm", "ortho_scale", "sensor_width_mm", "sensor_height_mm", "sensor_fit",
                "shift", "resolution", "pixel_aspect", "poses"}
_CONTOUR_KEYS = {"name", "pull", "scope", "anchor_segment", "anchor_supersegment", "anchor_depth", "distal_from",
                 "ik_supersegment", "weight", "anchor_frames", "points"}
_SETTING_KEYS = {"method", "interpolation", "prior_weight", "smoothness_weight", "translation_prior_weight",
                 "depth_prior_weight", "loss",
                 "loss_scale_px", "max_iterations", "pull_max_sweeps", "filter_sigma_frames"}


def _cmocap():
    from .. import cmocap  # The bundled native module, next to this package.
    return cmocap


def _check_keys(obj, allowed, where, required=()):
    if not isinstance(obj, dict):
        raise ValueError(f"solve job: {where}: expected an object")
    unknown = set(obj) - set(allowed)
    if unknown:
        raise ValueError(f"solve job: {where}: unknown keys {sorted(unknown)}")
    missing = set(required) - set(obj)
    if missing:
        raise ValueError(f"solve job: {where}: missing keys {sorted(missing)}")


def _enum(cm_enum, name, where):
    try:
        return getattr(cm_enum, str(name).upper())
    except AttributeError:
        raise ValueError(f"solve job: {where}: unknown value {name!r}") from None


def _camera(cm, spec):
    _check_keys(spec, _CAMERA_KEYS, "camera", required={"poses"})
    return cm.Camera(
        projection=_enum(cm.Projection, spec.get("projection", "PERSPECTIVE"), "camera.projection"),
        focal_length_mm=spec.get("focal_length_mm", 50.0), ortho_scale=spec.get("ortho_scale", 6.0),
        sensor_width_mm=spec.get("sensor_width_mm", 36.0), sensor_height_mm=spec.get("sensor_height_mm", 24.0),
        sensor_fit=_enum(cm.SensorFit, spec.get("sensor_fit", "AUTO"), "camera.sensor_fit"),
        shift_x=spec.get("shift", [0.0, 0.0])[0], shift_y=spec.get("shift", [0.0, 0.0])[1],
        resolution=tuple(spec.get("resolution", [1920, 1080])), pixel_aspect=tuple(spec.get("pixel_aspect", [1.0, 1.0])),
        poses=np.asarray(spec["poses"], dtype=np.float64))


def _settings(cm, spec, method_override):
    _check_keys(spec, _SETTING_KEYS, "settings")
    s = cm.SolveSettings()
    s.method = _enum(cm.SolveMethod, method_override or spec.get("method", "LEAST_SQUARES"), "settings.method")
    s.interpolation = _enum(cm.KeyInterpolation, spec.get("interpolation", "SMOOTH"), "settings.interpolation")
    ls = s.least_squares
    for key in ("prior_weight", "smoothness_weight", "translation_prior_weight", "depth_prior_weight", "loss_scale_px",
                "max_iterations"):
        if key in spec:
            setattr(ls, key, spec[key])
    if "loss" in spec:
        ls.loss = _enum(cm.RobustLoss, spec["loss"], "settings.loss")
    s.least_squares = ls
    if "pull_max_sweeps" in spec:
        pull = s.pull
        pull.max_sweeps = spec["pull_max_sweeps"]
        s.pull = pull
    if "filter_sigma_frames" in spec:
        f = s.filter_settings
        f.sigma_frames = spec["filter_sigma_frames"]
        s.filter_settings = f
        s.filter = True
    return s


def run_job(job: dict, base: pathlib.Path, method: str | None = None) -> poses_file.Poses:
    """Solves a parsed job (paths relative to `base`) and returns the poses of every frame."""
    cm = _cmocap()
    _check_keys(job, _JOB_KEYS, "(top level)", required=_JOB_KEYS - {"settings"})
    if job["format"] != JOB_FORMAT or job["version"] != 1:
        raise ValueError(f"solve job: expected format {JOB_FORMAT!r} version 1")
    rig = cm.Rig.load(str(base / job["rig"]))
    camera = _camera(cm, job["camera"])
    keys = poses_file.read_poses(base / job["key_poses"])
    if keys.segments != list(rig.segment_names):
        raise ValueError("solve job: the key poses' segments are not the rig's")
    key_frames = [int(f) for f in keys.frames]
    first = int(job["first_frame"])
    setups, points = [], []
    for i, c in enumerate(job["contours"]):
        where = f"contours[{i}]"
        _check_keys(c, _CONTOUR_KEYS, where, required={"points"})
        track = np.asarray(c["points"], dtype=np.float64)
        if track.ndim != 3 or track.shape[2] != 2:
            raise ValueError(f"solve job: {where}.points: expected frames x points x 2 numbers")
        anchors = []
        for frame in c.get("anchor_frames", key_frames):
            if frame not in key_frames or not 0 <= frame - first < len(track):
                raise ValueError(f"solve job: {where}: anchor frame {frame} is not a key frame inside the clip")
            k = key_frames.index(frame)
            pose = cm.Pose(keys.root_translations[k], keys.rotations[k])
            anchors.append(cm.anchor_contour(rig, pose, camera, frame, track[frame - first],
                                             segment=c.get("anchor_segment"), supersegment=c.get("anchor_supersegment"),
                                             depth=_enum(cm.AnchorDepth, c.get("anchor_depth", "OUTLINE"), where + ".anchor_depth")))
        setups.append(cm.ContourSetup(anchors, pull=_enum(cm.PullType, c.get("pull", "IMAGE_PLANE"), where + ".pull"),
                                      scope=_enum(cm.PullScope, c.get("scope", "OWN"), where + ".scope"),
                                      distal_from=c.get("distal_from"), ik_supersegment=c.get("ik_supersegment"),
                                      weight=float(c.get("weight", 1.0)), name=c.get("name", "")))
        points.append(track)
    settings = _settings(cm, job.get("settings", {}), method)
    rotations, translations, _ = cm.solve_motion(rig, camera, setups, key_frames, keys.rotations,
                                                 keys.root_translations, first, points, settings)
    frames = np.arange(first, first + len(rotations))
    return poses_file.Poses(rig.name, list(rig.segment_names), frames, rotations, translations)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m contour_mocap.core.solve_cli", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("job", type=pathlib.Path, help="solve job file (JSON)")
    parser.add_argument("--out", type=pathlib.Path, required=True, help="poses file to write")
    parser.add_argument("--method", choices=["least_squares", "pull", "interpolation"])
    args = parser.parse_args(argv)
    try:
        job = json.loads(args.job.read_text(encoding="utf-8"))
        poses = run_job(job, args.job.resolve().parent, args.method)
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    poses_file.write_poses(args.out, poses)
    print(f"wrote {len(poses.frames)} frames of {len(poses.segments)} segments to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
