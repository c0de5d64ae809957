#!/usr/bin/env python3
"""Accuracy of the kinematic solve against ground truth (docs/benchmarks.md, "Kinematic solve").

Motions: the horse rig (rigs/horse.json) walking and jumping with smooth joint motion within its limits, and
the CMU recording ../shared/data/cmu-mocap/131_02.bvh on the human rig (skipped when ../shared is absent).
Seen through an orthographic and a perspective camera that pan with the subject. Two kinds of contours, 20
horse / 16 human of 30 points, each on one segment: "outline" -- in every frame, the points of the segment's
outline (where the viewing ray grazes the body surface built from the rig's shape sections) at fixed heights
along it, on both sides, as a tracker that follows the image edge gives them (computed here independently of
cmocap, by scanning each cross-section); "material" -- surface points that were on the silhouette in frame 0,
followed as they turn. Perfect, or with 1 px Gaussian noise plus 10 % outliers (10-40 px) in every frame. Model
key frames every 10 frames from the ground truth; contours anchored in those frames (axis, surface or outline
anchors); the rest solved by key-frame interpolation alone, the paper's pull (distal scope) and least squares.
Errors over the non-key frames: geodesic angle of the segments that carry contours (and its swing part, without
twist about the segment's axis), and the distance between projected anchors and the perfect contour points.

Usage: /usr/bin/python3 tools/bench/bench_solve_accuracy.py [--build build] [--frames 101] [--only horse|human]
       [--contours outline|material|both] [--camera ...] [--methods ...] [--diagnose-anchors]  (see --help)
"""
import argparse
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
# ../shared from the project root; a git worktree under /work/wt/<name> finds it one level further up.
SHARED = next((p / "shared" for p in (ROOT.parent, ROOT.parent.parent) if (p / "shared").is_dir()), ROOT.parent / "shared")


# ---- quaternions [w, x, y, z], vectorised over leading axes ----
def qmul(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def qaxis(axis, angle):
    axis = np.asarray(axis, float)
    angle = np.asarray(angle, float)[..., None]
    return np.concatenate([np.cos(angle / 2), np.sin(angle / 2) * axis], axis=-1)


def geodesic_deg(a, b):
    d = np.abs(np.sum(a * b, axis=-1))
    return np.degrees(2 * np.arccos(np.clip(d, 0.0, 1.0)))


def swing_deg(a, b):
    """The angle of the swing part of a^-1 b about the segment's +Y (the error without twist about its axis)."""
    e = qmul(a * np.array([1.0, -1.0, -1.0, -1.0]), b)
    twist = e * np.array([1.0, 0.0, 1.0, 0.0])
    twist /= np.linalg.norm(twist, axis=-1, keepdims=True) + 1e-300
    swing = qmul(e, twist * np.array([1.0, -1.0, -1.0, -1.0]))
    return np.degrees(2 * np.arccos(np.clip(np.abs(swing[..., 0]), 0.0, 1.0)))


def euler_xyz(angles):
    """Blender's XYZ order: R = Rz Ry Rx."""
    x, y, z = np.moveaxis(angles, -1, 0)
    return qmul(qaxis([0, 0, 1], z), qmul(qaxis([0, 1, 0], y), qaxis([1, 0, 0], x)))


def camera_matrix(position, forward, up=(0.0, 0.0, 1.0)):
    """A Blender camera matrix_world at `position` looking along `forward` (its -Z) with `up` as +Y."""
    z = -np.asarray(forward, float)
    z /= np.linalg.norm(z)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, z, position
    return m


# ---- ground-truth motions ----
def limit_range(rig, s):
    info = rig.limit(s)
    if info is None:
        return np.full(3, -25.0), np.full(3, 25.0)
    if info["type"] == "euler":
        return np.asarray(info["min_degrees"]), np.asarray(info["max_degrees"])
    tw = info["twist_degrees"]
    return np.array([-20.0, tw[0], -20.0]), np.array([20.0, tw[1], 20.0])


def synthetic_motion(rig, frames, kind, seed):
    """Smooth joint motion within limits: per segment sinusoids around the middle of its range (legs and head
    swing most, vertebrae a little), projected onto the limits; the root travels forward (and jumps)."""
    rng = np.random.default_rng(seed)
    names = rig.segment_names
    t = np.arange(frames)
    period = 24.0 if kind == "walk" else 40.0
    rot = np.zeros((frames, len(names), 4))
    # Distribute supersegments (back, neck, tail) bend as a whole: one rotation shared among their joints.
    shared = {}
    for ss in rig.supersegments:
        if ss["mode"] == "distribute":
            w = np.asarray(ss["weights"], float)
            phase = rng.uniform(0, 2 * np.pi, 3)
            amp = np.radians([12.0, 4.0, 8.0]) if kind == "walk" else np.radians([25.0, 4.0, 8.0])
            whole = amp * np.sin(2 * np.pi * t[:, None] / period + phase)
            for name, share in zip(ss["segments"], w / w.sum()):
                shared[rig.index(name)] = whole * share
    for s, name in enumerate(names):
        if s in shared:
            rot[:, s] = [rig.project_to_limit(s, qaxis(v / (np.linalg.norm(v) + 1e-15), np.linalg.norm(v)))
                         for v in shared[s]]
            continue
        lo, hi = limit_range(rig, s)
        centre, half = (lo + hi) / 2, (hi - lo) / 2
        if s == 0:
            scale = np.array([0.04, 0.02, 0.03]) if kind == "walk" else np.array([0.15, 0.03, 0.03])
            half = np.full(3, 90.0)
            centre = np.zeros(3)
        elif name[0] in "LTC" and name[1:].isdigit() or name.startswith("Cd"):
            scale = np.full(3, 0.08)
        else:
            scale = np.array([0.45, 0.1, 0.2]) if kind == "walk" else np.array([0.6, 0.15, 0.25])
        phase = rng.uniform(0, 2 * np.pi, 3)
        side = np.pi if name.endswith(".R") else 0.0
        ang = centre * 0.5 + half * scale * np.sin(2 * np.pi * t[:, None] / period + phase + side)
        q = euler_xyz(np.radians(ang))
        rot[:, s] = [rig.project_to_limit(s, qq) for qq in q]
    trans = np.zeros((frames, 3))
    trans[:, 1] = -0.05 * t  # The horse faces -Y.
    if kind == "jump":
        u = (t % 50) / 50.0
        trans[:, 2] = 0.9 * 4 * u * (1 - u)
    else:
        trans[:, 2] = 0.03 * np.sin(4 * np.pi * t / period)
    return rot, trans


def bvh_motion(frames, step=4, first=0):
    """The CMU recording's frames first, first + step, ... posed on the human rig: (rotations, translations)."""
    sys.path.append(str(ROOT / "addon"))  # after a build/addon already on the path
    from contour_mocap.core import bvh, rig_file
    path = SHARED / "data" / "cmu-mocap" / "131_02.bvh"
    motion = bvh.load_bvh(str(path))
    human = rig_file.load_rig(str(ROOT / "rigs" / "human.json"))
    rot, trans = [], []
    for f in range(frames):
        r, tr = bvh.frame_pose(motion, human, first + f * step)
        rot.append(r)
        trans.append(tr)
    return np.array(rot), np.array(trans)


# ---- contours ----
def sections_of(rig, segment):
    sections = rig.shape(segment) or [{"t": 0.0, "center": (0.0, 0.0), "radius": (0.03, 0.03)},
                                      {"t": 1.0, "center": (0.0, 0.0), "radius": (0.03, 0.03)}]
    ts = np.array([s["t"] for s in sections])
    table = np.array([[s["center"][0], s["center"][1], s["radius"][0], s["radius"][1]] for s in sections])
    return ts, table


def section(ts, table, t):
    """Centre (x, z) and radii (x, z) at fractions t (any shape), linear between sections, held beyond."""
    return np.stack([np.interp(t, ts, table[:, k]) for k in range(4)], axis=-1)


def contour_heights(count):
    """Fractions along the segment of a contour's points (pairs: one on each side) and their sides."""
    k = np.arange(count)
    return 0.1 + 0.8 * (k // 2) / max(1, count // 2 - 1), np.where(k % 2 == 0, 1.0, -1.0)


def outline_points(rig, cm, gt_rot, gt_trans, cam, segment, count):
    """Material points on the segment's surface near its silhouette in frame 0, as (N, 3) local points."""
    world = rig.forward_kinematics(cm.Pose(gt_trans[0], gt_rot[0]))[segment]
    axis = world[:3, 1]
    view = world[:3, 3] - cam_pos(cam, 0)
    side_world = np.cross(axis, view)
    side_world /= np.linalg.norm(side_world)
    side = world[:3, :3].T @ side_world  # In the segment's frame (orthogonal to its +Y).
    ts, table = sections_of(rig, segment)
    length = rig.lengths[segment]
    t, sign = contour_heights(count)
    cx, cz, rx, rz = np.moveaxis(section(ts, table, t), -1, 0)
    # The ellipse point whose normal is along +-side: x = rx^2 sx / n, z = rz^2 sz / n.
    n = np.sqrt((rx * side[0]) ** 2 + (rz * side[2]) ** 2) + 1e-12
    return np.stack([cx + sign * rx ** 2 * side[0] / n, t * length, cz + sign * rz ** 2 * side[2] / n], axis=-1)


def silhouette_track(rig, cm, cam, gt_rot, gt_trans, segment, count, perspective, samples=240):
    """(F, N, 2) pixels: per frame, the points of the segment's outline at fixed heights along it, on its two
    sides -- where the viewing ray grazes the swept elliptical surface (normal N = dp/dy x dp/dtheta, from
    finite differences, orthogonal to the ray). Found by a dense scan of the cross-section for sign changes,
    refined by bisection; side +1 is where N . (Y x ray) > 0, the convention of cmocap's outline anchors."""
    ts, table = sections_of(rig, segment)
    length = rig.lengths[segment]
    t, sign = contour_heights(count)
    y = t * length

    def surface(yy, th):
        cx, cz, rx, rz = np.moveaxis(section(ts, table, yy / length), -1, 0)
        return np.stack([cx + rx * np.cos(th), yy + 0 * th, cz + rz * np.sin(th)], axis=-1)

    h = 1e-6 * length
    out = np.zeros((len(gt_rot), count, 2))
    for f in range(len(gt_rot)):
        world = rig.forward_kinematics(cm.Pose(gt_trans[f], gt_rot[f]))[segment]
        rot, origin = world[:3, :3], world[:3, 3]
        cam_world = CAMERAS[id(cam)][min(f, len(CAMERAS[id(cam)]) - 1)]
        eye = rot.T @ (cam_world[:3, 3] - origin)
        view = rot.T @ -cam_world[:3, 2]

        def grazing(th):
            yy = np.broadcast_to(y[:, None], th.shape)
            p = surface(yy, th)
            n = np.cross(surface(yy, th) - surface(yy - h, th), surface(yy, th + 1e-6) - surface(yy, th - 1e-6))
            ray = p - eye if perspective else np.broadcast_to(view, p.shape)
            side = n[..., 0] * ray[..., 2] - n[..., 2] * ray[..., 0]  # N . (Y x ray)
            return np.sum(ray * n, axis=-1), side, p

        th = np.linspace(0.0, 2 * np.pi, samples, endpoint=False)[None, :] + np.zeros((count, 1))
        g, side, _ = grazing(th)
        g_next = np.roll(g, -1, axis=1)
        ok = (np.sign(g) != np.sign(g_next)) & (side * sign[:, None] > 0)
        k = np.argmax(ok, axis=1)
        lo = th[np.arange(count), k]
        hi = lo + 2 * np.pi / samples
        g_lo = g[np.arange(count), k]
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            g_mid, _, _ = grazing(mid[:, None])
            same = np.sign(g_mid[:, 0]) == np.sign(g_lo)
            lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
            g_lo = np.where(same, g_mid[:, 0], g_lo)
        _, _, p = grazing((0.5 * (lo + hi))[:, None])
        local = p[:, 0]
        out[f] = cam.project(local @ rot.T + origin, f)
    return out


CAMERAS = {}


def cam_pos(cam, frame):
    return CAMERAS[id(cam)][min(frame, len(CAMERAS[id(cam)]) - 1)][:3, 3]


def make_cameras(cm, gt_trans, rest_root, side, distance):
    """Orthographic and perspective cameras that pan with the root, looking from `side`."""
    poses = []
    for tr in gt_trans:
        target = rest_root + tr
        target = np.array([target[0], target[1], rest_root[2] + 0.5 * tr[2]])
        poses.append(camera_matrix(target + side * distance, -side))
    poses = np.array(poses)
    ortho = cm.Camera(projection=cm.Projection.ORTHOGRAPHIC, ortho_scale=distance * 0.9, resolution=(1280, 720), poses=poses)
    persp = cm.Camera(projection=cm.Projection.PERSPECTIVE, focal_length_mm=35.0, resolution=(1280, 720), poses=poses)
    for c in (ortho, persp):
        CAMERAS[id(c)] = poses
    return {"orthographic": ortho, "perspective": persp}


def project_track(rig, cm, cam, gt_rot, gt_trans, segment, local):
    out = np.zeros((len(gt_rot), len(local), 2))
    homog = np.c_[local, np.ones(len(local))]
    for f in range(len(gt_rot)):
        world = rig.forward_kinematics(cm.Pose(gt_trans[f], gt_rot[f]))[segment]
        out[f] = cam.project((homog @ world.T)[:, :3], f)
    return out


def corrupt(tracks, rng):
    noisy = []
    for tr in tracks:
        t = tr + rng.normal(0.0, 1.0, tr.shape)
        mask = rng.random(tr.shape[:2]) < 0.10
        ang = rng.uniform(0, 2 * np.pi, tr.shape[:2])
        mag = rng.uniform(10.0, 40.0, tr.shape[:2])
        t[mask] += np.stack([np.cos(ang), np.sin(ang)], -1)[mask] * mag[mask, None]
        noisy.append(t)
    return noisy


# ---- one experiment ----
TRACKS = {}  # Perfect contours per (camera, motion, kind), shared by the perfect and noisy runs.


def reprojection_px(cm, solver, rot, trans, frames, perfect):
    """Distances (px) between the solution's projected anchors and the perfect contour points."""
    out = []
    for f in frames:
        projected = solver.project_anchors(int(f), cm.Pose(trans[f], rot[f]))
        out += [np.linalg.norm(projected[c] - perfect[c][f], axis=1) for c in range(len(perfect))]
    return np.concatenate(out)


# method -> (solve method, anchors)
METHODS = {
    "interpolation": ("INTERPOLATION", "AXIS"),
    "pull": ("PULL", "AXIS"),
    "pull, outline anchors": ("PULL", "OUTLINE"),
    "least squares, axis anchors": ("LEAST_SQUARES", "AXIS"),
    "least squares, surface anchors": ("LEAST_SQUARES", "SURFACE"),
    "least squares, outline anchors": ("LEAST_SQUARES", "OUTLINE"),
}


def run_case(cm, rig, cam, perspective, gt_rot, gt_trans, contour_segments, translation_segment, points_per_contour,
             contour_kind, noisy, rng, ls_options, methods):
    frames = len(gt_rot)
    keys = list(range(0, frames, 10))
    if keys[-1] != frames - 1:
        keys.append(frames - 1)
    key = (id(cam), id(gt_rot), contour_kind)
    if key not in TRACKS:
        if contour_kind == "material":
            locals_ = [outline_points(rig, cm, gt_rot, gt_trans, cam, s, points_per_contour) for s in contour_segments]
            TRACKS[key] = [project_track(rig, cm, cam, gt_rot, gt_trans, s, loc) for s, loc in zip(contour_segments, locals_)]
        else:
            TRACKS[key] = [silhouette_track(rig, cm, cam, gt_rot, gt_trans, s, points_per_contour, perspective)
                           for s in contour_segments]
    perfect = TRACKS[key]
    tracks = corrupt(perfect, rng) if noisy else perfect
    names = rig.segment_names
    anchors = {}
    for depth in {d for _, d in methods.values()}:
        anchors[depth] = [[cm.anchor_contour(rig, cm.Pose(gt_trans[k], gt_rot[k]), cam, k, tr[k], segment=names[s],
                                             depth=getattr(cm.AnchorDepth, depth)) for k in keys]
                          for s, tr in zip(contour_segments, tracks)]
    non_key = np.array([f for f in range(frames) if f not in keys])
    seg = np.array(contour_segments)
    results = {}
    for method, (solve_method, depth) in methods.items():
        pull = solve_method == "PULL"
        # The pull: the root's contour translates, the others turn every segment from the root down to theirs
        # about the image-plane normal (the paper's third scope: "any contour points distal to the segment"),
        # so segments without contours of their own (neck vertebrae, shoulder blades) are moved too.
        setup = [cm.ContourSetup(a, name=names[s], pull=cm.PullType.TRANSLATION if pull and s == translation_segment
                                 else cm.PullType.IMAGE_PLANE, scope=cm.PullScope.DISTAL)
                 for s, a in zip(contour_segments, anchors[depth])]
        settings = cm.SolveSettings()
        settings.method = getattr(cm.SolveMethod, solve_method)
        ls = settings.least_squares
        if ls_options.get("filter_sigma") and solve_method != "INTERPOLATION":
            settings.filter = True
            fs = settings.filter_settings
            fs.sigma_frames = ls_options["filter_sigma"]
            settings.filter_settings = fs
        for key, value in ls_options.items():
            if value is not None and key != "filter_sigma":
                setattr(ls, key, getattr(cm.RobustLoss, value) if key == "loss" else value)
        settings.least_squares = ls
        solver = cm.Solver(rig, cam, setup)
        start = time.perf_counter()
        rot, trans, _ = solver.solve_motion(keys, gt_rot[keys], gt_trans[keys], 0, tracks, settings)
        elapsed = time.perf_counter() - start
        ang = geodesic_deg(rot[non_key][:, seg], gt_rot[non_key][:, seg]).ravel()
        px = reprojection_px(cm, solver, rot, trans, non_key, perfect)
        swing = swing_deg(gt_rot[non_key][:, seg], rot[non_key][:, seg]).ravel()
        results[method] = dict(mean_deg=float(ang.mean()), p95_deg=float(np.percentile(ang, 95)),
                               swing_deg=float(swing.mean()),
                               mean_px=float(px.mean()), p95_px=float(np.percentile(px, 95)),
                               fps=frames / elapsed)
    return results


HORSE_CONTOURS = ["sacrum", "T12", "C5", "C2", "skull", "jaw", "Cd4",
                  "humerus.L", "radius.L", "metacarpus.L", "humerus.R", "radius.R", "metacarpus.R",
                  "femur.L", "tibia.L", "metatarsus.L", "femur.R", "tibia.R", "metatarsus.R", "scapula.L"]
HUMAN_CONTOURS = ["Hips", "lowerback", "Chest2", "Head", "LeftShoulder", "LeftElbow", "LeftWrist", "RightShoulder",
                  "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle", "RightHip", "RightKnee", "RightAnkle"]


def diagnose_anchors(cm, rig, frames, points):
    """How much of the least-squares error comes from the anchors (axis depth) and how much from the prior."""
    rot, trans = synthetic_motion(rig, frames, "walk", seed=1)
    rest_root = rig.forward_kinematics(rig.rest_pose())[0][:3, 3]
    cam = make_cameras(cm, trans, rest_root, np.array([1.0, 0.0, 0.0]), 9.0)["orthographic"]
    segs = [rig.index(n) for n in HORSE_CONTOURS]
    keys = list(range(0, frames, 10))
    local = [outline_points(rig, cm, rot, trans, cam, s, points) for s in segs]
    perfect = [project_track(rig, cm, cam, rot, trans, s, loc) for s, loc in zip(segs, local)]
    non_key = np.array([f for f in range(frames) if f not in keys])
    print("| anchors | prior weight | mean deg |\n|---|---|---|")
    for kind in ("axis depth (paper)", "surface", "exact material points"):
        setups = []
        for s, loc, tr in zip(segs, local, perfect):
            if kind.startswith("exact"):
                anchors = [cm.Anchors(rig, k, np.full(len(loc), s), loc) for k in keys]
            else:
                depth = cm.AnchorDepth.SURFACE if kind == "surface" else cm.AnchorDepth.AXIS
                anchors = [cm.anchor_contour(rig, cm.Pose(trans[k], rot[k]), cam, k, tr[k],
                                             segment=rig.segment_names[s], depth=depth) for k in keys]
            setups.append(cm.ContourSetup(anchors))
        for prior in (10.0, 1.0):
            settings = cm.SolveSettings()
            ls = settings.least_squares
            ls.prior_weight = ls.smoothness_weight = prior
            ls.adapt_prior_to_noise = False  # The weights as given: this diagnosis is about them.
            settings.least_squares = ls
            r, _, _ = cm.solve_motion(rig, cam, setups, keys, rot[keys], trans[keys], 0, perfect, settings)
            print(f"| {kind} | {prior:g} | {geodesic_deg(r[non_key][:, segs], rot[non_key][:, segs]).mean():.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--frames", type=int, default=101)
    parser.add_argument("--points", type=int, default=30, help="points per contour")
    parser.add_argument("--only", choices=["horse", "human"], help="run one rig only")
    parser.add_argument("--prior", type=float, help="least squares prior_weight (default: the library's)")
    parser.add_argument("--smooth", type=float, help="least squares smoothness_weight")
    parser.add_argument("--loss-scale", type=float, help="least squares loss_scale_px")
    parser.add_argument("--loss", choices=["NONE", "HUBER", "CAUCHY"], help="least squares robust loss")
    parser.add_argument("--contours", choices=["outline", "material", "both"], default="both",
                        help="outline: points at fixed heights on each segment's silhouette in every frame (what a "
                             "tracker following the image edge gives); material: surface points on the silhouette "
                             "of frame 0, followed as they turn away")
    parser.add_argument("--filter-sigma", type=float, help="turn the Gaussian motion filter on (sigma in frames)")
    parser.add_argument("--camera", choices=["orthographic", "perspective"], help="one camera only")
    parser.add_argument("--methods", help="semicolon-separated substrings of the method names to run")
    parser.add_argument("--prior-deviation", type=float, help="least squares prior_deviation_rad (noise-adapted prior)")
    parser.add_argument("--min-weight", type=float, help="least squares min_adapted_weight")
    parser.add_argument("--depth-prior", type=float, help="least squares depth_prior_weight (perspective: the root's "
                        "shift along the viewing ray; 10 = the translation prior, as before it existed)")
    parser.add_argument("--fixed-prior", action="store_true", help="least squares: no noise-adapted prior weights")
    parser.add_argument("--diagnose-anchors", action="store_true",
                        help="horse walk, orthographic, perfect contours: least squares with the paper's anchors and "
                             "with exact anchors (the true material points), at prior weights 10 and 1")
    args = parser.parse_args()
    ls_options = {"prior_weight": args.prior, "smoothness_weight": args.smooth, "loss_scale_px": args.loss_scale,
                  "loss": args.loss, "filter_sigma": args.filter_sigma,
                  "adapt_prior_to_noise": False if args.fixed_prior else None,
                  "prior_deviation_rad": args.prior_deviation, "min_adapted_weight": args.min_weight,
                  "depth_prior_weight": args.depth_prior}
    sys.path.insert(0, str(pathlib.Path(args.build) / "addon"))
    from contour_mocap import cmocap as cm

    horse = cm.Rig.load(str(ROOT / "rigs" / "horse.json"))
    if args.diagnose_anchors:
        diagnose_anchors(cm, horse, args.frames, args.points)
        return
    cases = []
    for kind in ("walk", "jump") if args.only != "human" else ():
        rot, trans = synthetic_motion(horse, args.frames, kind, seed=1 if kind == "walk" else 2)
        cases.append((f"horse {kind}", horse, rot, trans, HORSE_CONTOURS, np.array([1.0, 0.0, 0.0]), 9.0))
    if args.only == "horse":
        pass
    elif (SHARED / "data" / "cmu-mocap" / "131_02.bvh").exists():
        human = cm.Rig.load(str(ROOT / "rigs" / "human.json"))
        rot, trans = bvh_motion(args.frames * 2)
        side = np.array([0.6, -0.8, 0.15]) / np.linalg.norm([0.6, -0.8, 0.15])
        cases.append(("human CMU 131_02 (30 fps)", human, rot, trans, HUMAN_CONTOURS, side, 7.0))
        # Where the recording breaks the human rig's limits, the same motion projected onto the limits shows the
        # solve apart from that mismatch (rigs/human.json now covers the whole recording: the case is skipped).
        inside = np.array([[human.project_to_limit(s, q) for s, q in enumerate(frame)] for frame in rot])
        if not np.allclose(np.abs(np.sum(inside * rot, axis=-1)), 1.0):
            cases.append(("human CMU 131_02, projected onto the rig's limits", human, inside, trans, HUMAN_CONTOURS, side, 7.0))
    else:
        print("../shared absent: the CMU case is skipped")
    rng = np.random.default_rng(0)
    kinds = ("outline", "material") if args.contours == "both" else (args.contours,)
    methods = {m: METHODS[m] for m in METHODS if not args.methods or any(k in m for k in args.methods.split(";"))}
    print("| motion | camera | contours | method | mean deg | p95 deg | mean px | p95 px | mean deg without twist | frames/s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, rig, rot, trans, contour_names, side, distance in cases:
        segs = [rig.index(n) for n in contour_names]
        outside = sum(not rig.within_limit(s, q) for f in range(len(rot)) for s, q in enumerate(rot[f]))
        if outside:
            print(f"<!-- {name}: {outside} of {rot.shape[0] * rot.shape[1]} ground-truth rotations lie outside the rig's limits -->")
        rest_root = rig.forward_kinematics(rig.rest_pose())[0][:3, 3]
        cameras = make_cameras(cm, trans, rest_root, side, distance)
        for cam_name, cam in cameras.items():
            if args.camera and cam_name != args.camera:
                continue
            for kind in kinds:
                for noisy in (False, True):
                    res = run_case(cm, rig, cam, cam_name == "perspective", rot, trans, segs, segs[0], args.points,
                                   kind, noisy, rng, ls_options, methods)
                    label = f"{kind}, " + ("1 px + 10 % outliers" if noisy else "perfect")
                    for method in methods:
                        r = res[method]
                        print(f"| {name} | {cam_name} | {label} | {method} | {r['mean_deg']:.2f} | {r['p95_deg']:.2f} | "
                              f"{r['mean_px']:.2f} | {r['p95_px']:.2f} | {r['swing_deg']:.2f} | {r['fps']:.0f} |", flush=True)


if __name__ == "__main__":
    main()
