"""The solve's command line: a job file with a translating contour gives a poses file with that translation."""
import json
import pathlib
import subprocess
import sys

import numpy as np

from contour_mocap import cmocap
from contour_mocap.core import poses_file, solve_cli

RIG = pathlib.Path(__file__).resolve().parents[1] / "data" / "solve" / "arm_rig.json"


def make_job(tmp_path, shift_px=3.0):
    rig = cmocap.Rig.load(str(RIG))
    rest = rig.rest_pose()
    axes = rig.axis_endpoints(rest)[2]
    cam = cmocap.Camera.paper_orthographic(640, 480, 100.0)
    pts = cam.project(np.array([axes[0] + (axes[2] - axes[0]) * t for t in np.linspace(0.2, 0.8, 6)]))
    track = pts[None] + np.arange(5)[:, None, None] * np.array([shift_px, 0.0])
    keys = poses_file.Poses(rig.name, list(rig.segment_names), [0, 8], np.tile([1.0, 0, 0, 0], (2, len(rig), 1)),
                            np.zeros((2, 3)))
    poses_file.write_poses(tmp_path / "keys.poses.json", keys)
    job = {"format": "contour-mocap-solve-job", "version": 1, "rig": str(RIG), "key_poses": "keys.poses.json",
           "camera": {"projection": "ORTHOGRAPHIC", "ortho_scale": 6.4, "sensor_fit": "HORIZONTAL",
                      "resolution": [640, 480], "poses": np.eye(4).tolist()},
           "first_frame": 0, "settings": {"method": "LEAST_SQUARES"},
           "contours": [{"name": "arm", "pull": "TRANSLATION", "anchor_segment": "lower", "anchor_frames": [0],
                         "points": track.tolist()}]}
    path = tmp_path / "job.json"
    path.write_text(json.dumps(job))
    return path


def test_cli_writes_the_solved_poses(tmp_path):
    job = make_job(tmp_path)
    out = tmp_path / "out.poses.json"
    assert solve_cli.main([str(job), "--out", str(out), "--method", "pull"]) == 0
    poses = poses_file.read_poses(out)
    np.testing.assert_array_equal(poses.frames, np.arange(5))
    np.testing.assert_allclose(poses.root_translations[1:, 0], 0.03 * np.arange(1, 5), atol=1e-9)


def test_cli_reports_bad_jobs_with_exit_code_2(tmp_path):
    job = make_job(tmp_path)
    doc = json.loads(job.read_text())
    doc["contours"][0]["colour"] = "red"
    job.write_text(json.dumps(doc))
    result = subprocess.run([sys.executable, "-m", "contour_mocap.core.solve_cli", str(job), "--out",
                             str(tmp_path / "x.json")], capture_output=True, text=True,
                            env={"PYTHONPATH": str(pathlib.Path(solve_cli.__file__).parents[2])})
    assert result.returncode == 2
    assert "unknown keys ['colour']" in result.stderr


def test_cli_passes_the_depth_prior_weight_to_the_solver(tmp_path, capsys):
    job = make_job(tmp_path)
    doc = json.loads(job.read_text())
    doc["settings"]["depth_prior_weight"] = -1.0  # the solver refuses a negative weight: proof it got there
    job.write_text(json.dumps(doc))
    assert solve_cli.main([str(job), "--out", str(tmp_path / "x.json")]) == 2
    assert "weights must be finite and >= 0" in capsys.readouterr().err  # not "unknown keys"
