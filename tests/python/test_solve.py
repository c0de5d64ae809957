"""The solve through Python: cameras, anchoring, the clip entry point, the per-frame re-solve, bad input."""
import json
import pathlib

import numpy as np
import pytest

from contour_mocap import cmocap

RIG_PATH = pathlib.Path(__file__).resolve().parents[1] / "data" / "solve" / "arm_rig.json"


@pytest.fixture(scope="module")
def rig():
    return cmocap.Rig.load(str(RIG_PATH))


def camera():
    return cmocap.Camera.paper_orthographic(640, 480, 100.0)


def lower_points(rig, pose, cam, n=8):
    """Contour points along the 'lower' segment (index 2), a little off its axis."""
    axes = rig.axis_endpoints(pose)[2]
    head, tail, x = axes[0], axes[2], axes[1]
    side = (x - head) / np.linalg.norm(x - head)
    pts = [head + (tail - head) * t + side * 0.05 * (-1) ** i for i, t in enumerate(np.linspace(0.15, 0.85, n))]
    return cam.project(np.array(pts))


def test_blender_perspective_camera_projects_as_computed_by_hand():
    pose = np.eye(4)
    pose[:3, 3] = [0, 0, 10]  # Looking down -Z from 10 units up.
    cam = cmocap.Camera(focal_length_mm=50, sensor_width_mm=36, resolution=(1920, 1080), poses=pose)
    px = cam.project(np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]))
    k = 50 / 36 * 1920 / 10
    np.testing.assert_allclose(px, [[959.5, 539.5], [959.5 + k, 539.5 - k]], atol=1e-9)


def test_anchors_project_onto_the_contour_and_translation_is_recovered(rig):
    cam = camera()
    rest = rig.rest_pose()
    pts = lower_points(rig, rest, cam)
    anchors = cmocap.anchor_contour(rig, rest, cam, 0, pts, depth=cmocap.AnchorDepth.AXIS)
    assert list(anchors.segments) == [2] * len(pts)
    contour = cmocap.ContourSetup([anchors], pull=cmocap.PullType.TRANSLATION, name="arm")
    # Frames 0..4: the whole rig slides right 3 px per frame; keys at 0 and 4 hold it still (bad prior).
    shift = np.arange(5)[:, None, None] * np.array([3.0, 0.0])
    points = [pts[None, :, :] + shift]
    keys = np.tile([1.0, 0, 0, 0], (2, len(rig), 1))
    settings = cmocap.SolveSettings()
    settings.method = cmocap.SolveMethod.PULL
    rot, trans, rms = cmocap.solve_motion(rig, cam, [contour], [0, 10], keys, np.zeros((2, 3)), 0, points, settings)
    assert rot.shape == (5, len(rig), 4) and trans.shape == (5, 3)
    np.testing.assert_allclose(trans[1:, 0], 0.03 * np.arange(1, 5), atol=1e-9)
    assert np.all(rms < 1e-6)


def test_solve_frame_follows_a_dragged_point_from_a_warm_start(rig):
    cam = camera()
    rest = rig.rest_pose()
    pts = lower_points(rig, rest, cam)
    anchors = cmocap.anchor_contour(rig, rest, cam, 0, pts, segment="lower", depth=cmocap.AnchorDepth.AXIS)
    solver = cmocap.Solver(rig, cam, [cmocap.ContourSetup([anchors], pull=cmocap.PullType.IMAGE_PLANE)])
    # Rotate the contour 20 degrees about lower's head (image y is down: a visual clockwise turn is +Z).
    head = cam.project(rig.axis_endpoints(rest)[2][:1])[0]
    a = np.radians(-20.0)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    moved = (pts - head) @ rot.T + head
    for method in (cmocap.SolveMethod.PULL, cmocap.SolveMethod.LEAST_SQUARES):
        settings = cmocap.SolveSettings()
        settings.method = method
        ls = settings.least_squares
        ls.prior_weight = 1e-4
        settings.least_squares = ls
        pose, rms = solver.solve_frame(0, [moved], rest, rest, None, settings)
        assert rms < 1e-3
        angle = 2 * np.degrees(np.arccos(min(1.0, abs(pose.rotations[2][0]))))
        assert angle == pytest.approx(20.0, abs=0.01)
        assert rig.within_limit(2, pose.rotations[2])


def test_bad_input_gives_value_errors(rig):
    cam = camera()
    rest = rig.rest_pose()
    pts = lower_points(rig, rest, cam)
    anchors = cmocap.anchor_contour(rig, rest, cam, 0, pts)
    contour = cmocap.ContourSetup([anchors])
    keys = np.tile([1.0, 0, 0, 0], (1, len(rig), 1))
    with pytest.raises(ValueError, match="points"):  # Wrong number of points.
        cmocap.solve_motion(rig, cam, [contour], [0], keys, np.zeros((1, 3)), 0, [pts[None, :3]])
    bad = pts.copy()
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        cmocap.solve_motion(rig, cam, [contour], [0], keys, np.zeros((1, 3)), 0, [bad[None]])
    with pytest.raises(ValueError, match="tail"):  # Unknown segment name.
        cmocap.anchor_contour(rig, rest, cam, 0, pts, segment="tail")
    with pytest.raises(ValueError, match="neck"):  # Unknown supersegment name.
        cmocap.Solver(rig, cam, [cmocap.ContourSetup([anchors], ik_supersegment="neck")])
    doc = json.loads(RIG_PATH.read_text())
    doc["segments"][3]["name"] = "paw"
    doc["supersegments"][0]["segments"][2] = "paw"
    other = cmocap.Rig.from_json(json.dumps(doc))
    with pytest.raises(ValueError, match="another rig"):
        cmocap.Solver(other, cam, [contour])
    with pytest.raises(ValueError, match="segments"):  # Key poses for a different segment count.
        cmocap.solve_motion(rig, cam, [contour], [0], keys[:, :3], np.zeros((1, 3)), 0, [pts[None]])


def test_filter_and_interpolation_through_python():
    keys = np.array([[[1.0, 0, 0, 0]], [[np.cos(0.5), 0, 0, np.sin(0.5)]]])
    rot, trans = cmocap.interpolate_key_frames([0, 10], keys, np.zeros((2, 3)), 0, 11, cmocap.KeyInterpolation.LINEAR)
    np.testing.assert_allclose(2 * np.arctan2(rot[:, 0, 3], rot[:, 0, 0]), np.linspace(0, 1.0, 11), atol=1e-12)
    flipped = rot.copy()
    flipped[1::2] *= -1  # Same rotations, alternating signs: the filter must not see flips.
    out, _ = cmocap.filter_motion(flipped, trans, cmocap.FilterSettings())
    assert np.all(np.sum(out[1:, 0] * out[:-1, 0], axis=1) > 0)
    np.testing.assert_allclose(np.abs(np.sum(out[:, 0] * rot[:, 0], axis=1)), 1.0, atol=1e-6)


def test_outline_anchors_follow_the_silhouette_as_the_segment_twists(rig):
    """'lower' is an elliptic cylinder (radii 0.08 / 0.06 in local X / Z, centre z = 0.03) seen down world -Z.
    Outline anchors made at rest stay on its silhouette when it twists about its axis: their distance from
    the projected axis is the extreme of the twisted ellipse across the image, found here by dense sampling."""
    cam = camera()
    rest = rig.rest_pose()
    world = rig.forward_kinematics(rest)[2]
    heights = np.linspace(0.1, 0.7, 8)
    sides = np.where(np.arange(8) % 2 == 0, 0.08, -0.08)
    local = np.c_[sides, heights, np.full(8, 0.03), np.ones(8)]
    contour = cam.project((local @ world.T)[:, :3])
    anchors = cmocap.anchor_contour(rig, rest, cam, 0, contour, segment="lower")  # OUTLINE by default.
    assert set(np.abs(anchors.sides)) == {1}
    np.testing.assert_allclose(anchors.along, heights, atol=1e-6)
    copy = cmocap.Anchors(rig, 0, anchors.segments, anchors.local, sides=anchors.sides, along=anchors.along)
    solver = cmocap.Solver(rig, cam, [cmocap.ContourSetup([copy])])
    np.testing.assert_allclose(solver.project_anchors(0, rest)[0], contour, atol=1e-6)

    twisted = rig.rest_pose()
    a = np.radians(30.0)
    rotations = twisted.rotations.copy()
    rotations[2] = [np.cos(a / 2), 0.0, np.sin(a / 2), 0.0]  # About the segment's own +Y.
    twisted.rotations = rotations
    w = rig.forward_kinematics(twisted)[2]
    th = np.linspace(0, 2 * np.pi, 200001)
    ellipse = np.c_[0.08 * np.cos(th), np.zeros_like(th), 0.03 + 0.06 * np.sin(th)] @ w[:3, :3].T
    across = np.cross([0.0, 0.0, -1.0], w[:3, 1])
    extent = ellipse @ across
    projected = solver.project_anchors(0, twisted)[0]
    head_px = cam.project(w[:3, 3][None])[0]
    across_px = cam.project((w[:3, 3] + across)[None])[0] - head_px
    offsets = (projected - head_px) @ across_px / np.dot(across_px, across_px)
    for side, offset in zip(anchors.sides, offsets):
        assert offset == pytest.approx(extent.max() if offset > 0 else extent.min(), abs=1e-6)
    assert len({np.sign(o) for o in offsets}) == 2
    with pytest.raises(ValueError, match="sides"):
        cmocap.Anchors(rig, 0, anchors.segments, anchors.local, sides=np.full(8, 2.0), along=anchors.along)
