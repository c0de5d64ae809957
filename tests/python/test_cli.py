"""The batch command line: argument errors, file handling, the feature image it writes, and how
tracked frames reach the output file."""
import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

from conftest import ADDON_STAGE
from contour_mocap import cmocap
from contour_mocap.core import cli
from contour_mocap.core import contour_file as cf


def run_cli(*args):
    env = dict(os.environ, PYTHONPATH=str(ADDON_STAGE))
    return subprocess.run([sys.executable, "-m", "contour_mocap.core.cli", *map(str, args)], capture_output=True,
                          text=True, env=env)


@pytest.fixture
def step_clip(tmp_path):
    """Three 80x40 PNG frames, black left of column 30 + frame index, white from there on."""
    folder = tmp_path / "clip"
    folder.mkdir()
    for i in range(3):
        frame = np.zeros((40, 80), np.uint8)
        frame[:, 30 + i:] = 255
        cmocap.write_image(str(folder / f"{i:03d}.png"), frame)
    return folder


def test_feature_command_writes_the_edge_image_of_the_frame(step_clip, tmp_path):
    out = tmp_path / "edges" / "f.png"
    out.parent.mkdir()
    result = run_cli("feature", "--video", step_clip, "--frame", 2, "--out", out, "--edges", "canny")
    assert result.returncode == 0, result.stderr
    edges = cmocap.VideoFrames(str(out.parent)).grey(0)
    columns = set(np.nonzero(edges[2:-2] > 128)[1])
    assert columns and columns <= {31, 32}  # the step of frame 2 lies between columns 31 and 32
    result = run_cli("feature", "--video", step_clip, "--frame", 0, "--out", out, "--channel", "value", "--invert")
    assert result.returncode == 0, result.stderr
    np.testing.assert_array_equal(cmocap.VideoFrames(str(out.parent)).grey(0)[0, 28:32], [255, 255, 0, 0])


def test_feature_command_reports_bad_input_without_a_traceback(step_clip, tmp_path):
    result = run_cli("feature", "--video", tmp_path / "nothing.mp4", "--frame", 0, "--out", tmp_path / "x.png")
    assert result.returncode == 1 and "nothing.mp4" in result.stderr and "Traceback" not in result.stderr
    result = run_cli("feature", "--video", step_clip, "--frame", 3, "--out", tmp_path / "x.png")
    assert result.returncode == 1 and "frame 3 is outside the clip's frames 0..2" in result.stderr
    result = run_cli("feature", "--video", step_clip, "--frame", 0, "--out", tmp_path / "no" / "x.png")
    assert result.returncode == 1 and "cannot write image" in result.stderr
    result = run_cli("feature", "--video", step_clip, "--frame", 0, "--out", tmp_path / "x.png", "--blur", "-1")
    assert result.returncode == 1 and "blur_sigma must be >= 0" in result.stderr


@pytest.mark.parametrize("args, message", [
    ([], "the following arguments are required: command"),
    (["track", "--video", "v.mp4", "--out", "o.json"], "the following arguments are required: --contours"),
    (["feature", "--video", "v.mp4", "--frame", "one", "--out", "o.png"], "invalid int value: 'one'"),
    (["feature", "--video", "v.mp4", "--frame", "0", "--out", "o.png", "--edges", "sobel"], "invalid choice: 'sobel'"),
])
def test_command_line_errors_exit_with_status_2(args, message):
    result = run_cli(*args)
    assert result.returncode == 2 and message in result.stderr


# ---- track: the real tracker on a clip with known motion -------------------------------------------

SQUARE = np.array([[20.0, 20.0], [30.0, 20.0], [40.0, 20.0], [40.0, 30.0], [40.0, 40.0], [30.0, 40.0],
                   [20.0, 40.0], [20.0, 30.0]]) - 0.5  # on the square's boundary at frame 0
FRAMES = 6


@pytest.fixture
def moving_square(tmp_path):
    """Six 80x60 frames: a textured bright square 20 px wide moving 1 px right per frame on a dark ground."""
    folder = tmp_path / "square"
    folder.mkdir()
    texture = np.random.default_rng(3).integers(170, 255, size=(20, 20)).astype(np.uint8)
    for i in range(FRAMES):
        frame = np.full((60, 80), 30, np.uint8)
        frame[20:40, 20 + i:40 + i] = texture
        cmocap.write_image(str(folder / f"{i:03d}.png"), frame)
    return folder


def _distance_to_square(points, frame):
    """Distance of each point to the true square boundary at FRAME (pixel-edge coordinates)."""
    x0, x1, y0, y1 = 19.5 + frame, 39.5 + frame, 19.5, 39.5
    dx = np.maximum(np.maximum(x0 - points[:, 0], points[:, 0] - x1), 0.0)
    dy = np.maximum(np.maximum(y0 - points[:, 1], points[:, 1] - y1), 0.0)
    inside = (dx == 0) & (dy == 0)
    edge = np.minimum.reduce([np.abs(points[:, 0] - x0), np.abs(points[:, 0] - x1),
                              np.abs(points[:, 1] - y0), np.abs(points[:, 1] - y1)])
    return np.where(inside, edge, np.hypot(dx, dy))


def _shot(tmp_path, video=None):
    shot = cf.ContourFile([cf.Contour("body", True, {}, keys={1: SQUARE + [1.0, 0.0]}),
                           cf.Contour("side", False, {}, keys={0: SQUARE[[0, 7, 6]]})], video=video)
    path = tmp_path / "in.json"
    cf.save(shot, path)
    return path


def test_track_follows_the_square_and_writes_every_frame_of_each_range(moving_square, tmp_path):
    out = tmp_path / "out.json"
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(_shot(tmp_path)),
                     "--out", str(out)]) == 0
    result = cf.load(out)
    body, side = result.contours
    assert sorted(body.tracked) == list(range(1, FRAMES)) and sorted(side.tracked) == list(range(FRAMES))
    for contour in (body, side):
        for frame, tracked in contour.tracked.items():
            assert _distance_to_square(tracked.points, frame).max() < 1.0, (contour.name, frame)
            assert 0.0 <= tracked.confidence <= 1.0 and tracked.outside == ()
    # The middle point of the open contour on the left side moved with the square, 1 px per frame.
    for frame, tracked in side.tracked.items():
        assert abs(tracked.points[1, 0] - (19.5 + frame)) < 0.75, frame
    assert result.frame_size == (80, 60)


def test_track_carries_a_follower_with_the_contour_it_follows(moving_square, tmp_path, capsys):
    top = np.array([[22.0, 19.5], [30.0, 19.5], [38.0, 19.5]])  # the square's top edge at frame 0
    shot = cf.ContourFile([cf.Contour("body", True, {}, keys={0: SQUARE}),
                           cf.Contour("top", False, {}, keys={0: top}, follow="body")])
    contours, out = tmp_path / "in.json", tmp_path / "out.json"
    cf.save(shot, contours)
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out", str(out)]) == 0
    result = cf.load(out)
    assert result.contour("top").follow == "body"
    for frame, tracked in result.contour("top").tracked.items():
        np.testing.assert_allclose(tracked.points, top + [frame, 0.0], atol=0.75, err_msg=f"frame {frame}")
    # Tracked without the contour it follows: on its own, said so.
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out", str(out),
                     "--contour", "top"]) == 0
    assert "top: follows 'body', which is not being tracked: tracked on its own" in capsys.readouterr().err


def test_track_takes_the_points_between_setting_from_the_contour_file(moving_square, tmp_path):
    # The square's four corners only, with points every 4 px between them for the tracking: four come back.
    corners = SQUARE[[0, 2, 4, 6]]
    shot = cf.ContourFile([cf.Contour("body", True, {"max_spacing": 4.0}, keys={0: corners})])
    contours, out = tmp_path / "in.json", tmp_path / "out.json"
    cf.save(shot, contours)
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out", str(out)]) == 0
    body = cf.load(out).contour("body")
    assert body.settings == {"max_spacing": 4.0} and sorted(body.tracked) == list(range(FRAMES))
    for frame, tracked in body.tracked.items():
        assert tracked.points.shape == (4, 2)
        np.testing.assert_allclose(tracked.points, corners + [frame, 0.0], atol=1.0, err_msg=f"frame {frame}")
    # The setting reached the tracker: without it the four corners are tracked otherwise.
    cf.save(cf.ContourFile([cf.Contour("body", True, {}, keys={0: corners})]), contours)
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out", str(out)]) == 0
    alone = cf.load(out).contour("body").tracked[FRAMES - 1].points
    assert not np.array_equal(alone, body.tracked[FRAMES - 1].points)


def test_track_takes_a_key_drawn_the_other_way_round_the_contours_way(moving_square, tmp_path):
    # The key at the last frame drawn anew, backwards: tracked to as given, every point would cross over.
    key = (SQUARE + [FRAMES - 1.0, 0.0])[::-1]
    shot = cf.ContourFile([cf.Contour("body", True, {}, keys={0: SQUARE, FRAMES - 1: key})])
    contours, out = tmp_path / "in.json", tmp_path / "out.json"
    cf.save(shot, contours)
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out", str(out)]) == 0
    body = cf.load(out).contour("body")
    area = lambda p: 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    for frame, tracked in body.tracked.items():
        assert _distance_to_square(tracked.points, frame).max() < 1.0, frame
        assert np.sign(area(tracked.points)) == np.sign(area(SQUARE)), frame
    # The key's own points come back, numbered the contour's way.
    last = body.tracked[FRAMES - 1].points
    assert sorted(map(tuple, last)) == sorted(map(tuple, key))


def test_track_backward_with_chosen_contour_and_video_from_the_file(moving_square, tmp_path):
    contours = _shot(tmp_path, video=os.path.relpath(moving_square, tmp_path))
    status = cli.main(["track", "--contours", str(contours), "--out", str(contours), "--contour", "body",
                       "--start", "1", "--end", "0"])
    assert status == 0
    body, side = cf.load(contours).contours
    assert sorted(body.tracked) == [0, 1] and side.tracked == {}
    assert _distance_to_square(body.tracked[0].points, 0).max() < 1.0


def test_track_reports_file_and_range_problems(moving_square, tmp_path, capsys):
    def track(*extra, contours=None):
        contours = contours or _shot(tmp_path)
        return cli.main(["track", "--video", str(moving_square), "--contours", str(contours), "--out",
                         str(tmp_path / "out.json"), *extra])

    assert track(contours=tmp_path / "missing.json") == 1
    assert "missing.json" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text(json.dumps({"format": cf.FORMAT, "version": 1, "contours": [{"name": "x"}]}))
    assert track(contours=tmp_path / "bad.json") == 1
    assert "contours[0]: missing field(s) closed, keys" in capsys.readouterr().err
    assert track("--start", "0", "--contour", "body") == 1
    assert "contour 'body': no key or tracked contour at the start frame 0" in capsys.readouterr().err
    assert track("--end", "9") == 1
    assert "end frame 9 is outside the clip's frames 0..5" in capsys.readouterr().err
    assert track("--contour", "tail") == 1
    assert "has no contour named tail" in capsys.readouterr().err
    bad_setting = tmp_path / "bad_setting.json"
    cf.save(cf.ContourFile([cf.Contour("body", True, {"search_range": -4.0}, keys={0: SQUARE})]), bad_setting)
    assert track(contours=bad_setting) == 1
    assert "settings.search_range must be between 0 and 4096 (got -4)" in capsys.readouterr().err
    assert not (tmp_path / "out.json").exists()  # nothing written when anything failed


def test_a_frame_that_cannot_be_read_stops_tracking_and_keeps_what_was_tracked(moving_square, tmp_path, capsys):
    (moving_square / "004.png").write_bytes(b"not an image")  # a file damaged on its way
    shot = cf.ContourFile([cf.Contour("body", True, {}, keys={0: SQUARE})])
    cf.save(shot, tmp_path / "in.json")
    out = tmp_path / "out.json"
    assert cli.main(["track", "--video", str(moving_square), "--contours", str(tmp_path / "in.json"),
                     "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "cannot read image" in err and "004.png" in err and f"the frames tracked before it are written to {out}" in err
    kept = cf.load(out).contours[0].tracked
    assert sorted(kept) == [0, 1, 2, 3]
    for frame, tracked in kept.items():
        assert _distance_to_square(tracked.points, frame).max() < 1.0, frame


def test_ctrl_c_stops_tracking_and_keeps_what_was_tracked(tmp_path):
    # 300 frames of a square swaying left and right: long enough to interrupt at a tenth of the way.
    folder = tmp_path / "long"
    folder.mkdir()
    texture = np.random.default_rng(4).integers(170, 255, size=(40, 40)).astype(np.uint8)
    count = 300
    for i in range(count):
        frame = np.full((120, 160), 30, np.uint8)
        x = 60 + int(round(20 * np.sin(i / 10)))
        frame[40:80, x:x + 40] = texture
        cmocap.write_image(str(folder / f"{i:03d}.png"), frame)
    box = np.array([[60, 40], [99, 40], [99, 79], [60, 79]], float)
    contours = tmp_path / "in.json"
    cf.save(cf.ContourFile([cf.Contour("box", True, {}, keys={0: box})]), contours)
    out = tmp_path / "out.json"
    env = dict(os.environ, PYTHONPATH=str(ADDON_STAGE))
    run = subprocess.Popen([sys.executable, "-m", "contour_mocap.core.cli", "track", "--video", str(folder),
                            "--contours", str(contours), "--out", str(out)], stderr=subprocess.PIPE, text=True, env=env)
    first = run.stderr.readline()
    assert first.startswith("tracking: 10 % (")
    run.send_signal(signal.SIGINT)
    rest = run.stderr.read()
    assert run.wait() == 130
    assert "stopped by Ctrl-C; the frames tracked by then are written to" in rest
    kept = cf.load(out).contours[0].tracked
    # The start frame and the first frames tracked, a tenth or more but not all.
    assert count // 10 < len(kept) < count and sorted(kept) == list(range(len(kept)))
    assert f"box: tracked {len(kept)} frames of {count}" in rest
    # They are the frames a full run gives.
    full = tmp_path / "full.json"
    assert cli.main(["track", "--video", str(folder), "--contours", str(contours), "--out", str(full)]) == 0
    whole = cf.load(full).contours[0].tracked
    assert len(whole) == count
    for frame, tracked in kept.items():
        np.testing.assert_array_equal(tracked.points, whole[frame].points)
