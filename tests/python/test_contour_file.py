"""The JSON contour file: round trips exactly, and every kind of bad content raises a ValueError that
names the place."""
import copy
import json

import numpy as np
import pytest

from contour_mocap.core import contour_file as cf


def _example():
    square = np.array([[10.0, 10.0], [30.5, 10.0], [30.5, 30.25], [10.0, 30.25]])
    body = cf.Contour("body", closed=True, settings={"snake": {"elasticity": 0.1}, "motion": "lk"},
                      keys={0: square, 20: square + 5.0})
    body.tracked = {f: cf.TrackedFrame(square + f * 0.25, 1.0 - f / 100, (1,) if f == 3 else ()) for f in range(21)}
    leg = cf.Contour("front leg", closed=False, keys={4: np.array([[1.0, 2.0], [3.0, 4.0]])}, follow="body")
    return cf.ContourFile([body, leg], video="clip.mp4", frame_size=(320, 240))


def _valid_dict():
    return cf.to_dict(_example())


def _same(a, b):
    assert (a.video, a.frame_size) == (b.video, b.frame_size)
    assert [c.name for c in a.contours] == [c.name for c in b.contours]
    for x, y in zip(a.contours, b.contours):
        assert (x.closed, x.settings, x.follow, sorted(x.keys), sorted(x.tracked)) == (
            y.closed, y.settings, y.follow, sorted(y.keys), sorted(y.tracked))
        for f in x.keys:
            np.testing.assert_array_equal(x.keys[f], y.keys[f])
        for f in x.tracked:
            np.testing.assert_array_equal(x.tracked[f].points, y.tracked[f].points)
            assert (x.tracked[f].confidence, x.tracked[f].outside) == (y.tracked[f].confidence, y.tracked[f].outside)


def test_save_then_load_gives_back_every_value_exactly(tmp_path):
    original = _example()
    original.contours[0].keys[0][0] = [0.1 + 0.2, 1e-17]  # values JSON must carry to the last bit
    path = tmp_path / "shot.json"
    cf.save(original, path)
    back = cf.load(path)
    _same(original, back)
    assert back.contours[0].keys[0].dtype == np.float64 and back.contours[0].keys[0].shape == (4, 2)
    assert back.contour("front leg").point_count == 2
    np.testing.assert_array_equal(back.contour("body").points_at(3), original.contours[0].tracked[3].points)
    assert back.contour("body").points_at(99) is None
    with pytest.raises(KeyError, match="no contour named 'tail'"):
        back.contour("tail")
    cf.save(back, path)
    assert json.loads(path.read_text()) == cf.to_dict(original)


def test_saved_file_has_the_documented_layout(tmp_path):
    cf.save(_example(), tmp_path / "shot.json")
    data = json.loads((tmp_path / "shot.json").read_text())
    assert (data["format"], data["version"], data["video"], data["frame_size"]) == (cf.FORMAT, 1, "clip.mp4", [320, 240])
    body = data["contours"][0]
    assert set(body) == {"name", "closed", "settings", "keys", "tracked"}
    assert data["contours"][1]["follow"] == "body"
    assert body["keys"][1] == {"frame": 20, "points": [[15.0, 15.0], [35.5, 15.0], [35.5, 35.25], [15.0, 35.25]]}
    assert body["tracked"][3]["outside"] == [1] and "outside" not in body["tracked"][4]
    assert body["tracked"][2]["confidence"] == pytest.approx(0.98)


def _broken(change):
    data = copy.deepcopy(_valid_dict())
    change(data)
    return data


def _set(path, value):
    def change(data):
        target = data
        for step in path[:-1]:
            target = target[step]
        target[path[-1]] = value
    return change


BAD = [
    (_set(["format"], "something else"), "format must be 'contour-mocap-contours'"),
    (_set(["version"], 7), "version 7 is newer than this reader"),
    (_set(["version"], "1"), "version must be a positive integer"),
    (_set(["contours"], {}), "contours must be a list"),
    (_set(["frame_size"], [320]), "frame_size must be"),
    (_set(["extra"], 1), "unknown field(s) extra"),
    (_set(["contours", 0, "name"], ""), "contours[0]: name must be a non-empty string"),
    (_set(["contours", 1, "name"], "body"), "contour names must be unique, repeated: body"),
    (_set(["contours", 0, "closed"], 1), "contours[0] 'body': closed must be true or false"),
    (_set(["contours", 0, "settings"], [1, 2]), "settings must be a JSON object"),
    (_set(["contours", 0, "keys"], []), "'body': needs at least one key frame"),
    (_set(["contours", 0, "keys", 1, "frame"], -3), "keys[1]: frame must be an integer >= 0, got -3"),
    (_set(["contours", 0, "keys", 1, "frame"], 0), "keys[1] (frame 0): frame 0 appears twice in keys"),
    (_set(["contours", 0, "keys", 0, "points", 2], [1.0, float("nan")]), "keys[0] (frame 0): point 2 is not finite"),
    (_set(["contours", 0, "keys", 0, "points", 2], [1.0, float("inf")]), "point 2 is not finite"),
    (_set(["contours", 0, "keys", 0, "points", 1], [1.0, "2"]), "point 1 must be [x, y] with two numbers"),
    (_set(["contours", 0, "keys", 0, "points", 1], [1.0, 2.0, 3.0]), "point 1 must be [x, y]"),
    (_set(["contours", 0, "keys", 0, "points"], [[0, 0], [1, 1]]), "a closed contour needs at least 3 points, got 2"),
    (_set(["contours", 1, "keys", 0, "points"], [[0, 0]]), "an open contour needs at least 2 points, got 1"),
    (_set(["contours", 0, "keys", 1, "points"], [[0, 0], [1, 1], [2, 0]]),
     "keys frame 20 has 3 points but key frame 0 has 4"),
    (_set(["contours", 0, "tracked", 5, "points"], [[0, 0], [1, 1], [2, 0]]), "tracked frame 5 has 3 points"),
    (_set(["contours", 0, "tracked", 5, "confidence"], 1.5), "tracked[5] (frame 5): confidence must be a number in [0, 1]"),
    (_set(["contours", 0, "tracked", 5, "outside"], [9]), "outside must be a list of point indices in 0..3"),
    (_set(["contours", 0, "tracked", 5, "colour"], "red"), "tracked[5]: unknown field(s) colour"),
    (lambda d: d["contours"][0]["tracked"][5].pop("confidence"), "tracked[5]: missing field(s) confidence"),
    (_set(["contours", 1, "follow"], "tail"), "contours[1] 'front leg': follows 'tail', which is not a contour"),
    (_set(["contours", 1, "follow"], "front leg"), "contours[1] 'front leg': follows itself"),
    (_set(["contours", 1, "follow"], 3), "follow must be the name of another contour"),
    (_set(["contours", 0, "follow"], "front leg"), "follows 'front leg', which itself follows 'body'"),
]


@pytest.mark.parametrize("change, message", BAD)
def test_bad_content_raises_value_error_naming_the_problem(change, message):
    with pytest.raises(ValueError) as error:
        cf.from_dict(_broken(change))
    assert message in str(error.value)


def test_load_names_the_file_and_bad_save_leaves_the_old_file(tmp_path):
    path = tmp_path / "shot.json"
    path.write_text("{not json")
    with pytest.raises(ValueError, match="shot.json: not JSON"):
        cf.load(path)
    with pytest.raises(OSError):
        cf.load(tmp_path / "missing.json")
    cf.save(_example(), path)
    before = path.read_text()
    bad = _example()
    bad.contours[1].keys[4][0, 0] = np.nan
    with pytest.raises(ValueError, match="'front leg' keys\\[0\\] \\(frame 4\\): point 0 is not finite"):
        cf.save(bad, path)
    assert path.read_text() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["shot.json"]  # no temporary file left behind
