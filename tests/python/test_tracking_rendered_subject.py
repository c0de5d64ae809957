"""The tracker on a subject other than the DAVIS clip: the bundled horse rig, skinned and rendered by Blender
over a real photograph with its legs swinging, its exact outline taken from the render's alpha
(tools/bench/make_rendered_sequence.py), scored with the shared protocol (../shared/eval/contour_protocol.py).

At 640x360 the defaults score 0.895 unassisted (lowest frame 0.808); the protocol's LK baseline 0.729 (0.378).
Takes about 40 s (Blender renders 50 frames). Skipped without Blender or ../shared.
"""
import shutil
import sys

import pytest

from conftest import ROOT, SHARED

pytestmark = pytest.mark.skipif(
    shutil.which("blender") is None or not (SHARED / "eval" / "contour_protocol.py").exists()
    or not (SHARED / "data" / "davis" / "horsejump-high").is_dir(),
    reason="needs Blender and ../shared (the protocol and the background photograph)")


def test_a_rendered_horse_swinging_its_legs_is_tracked_unassisted(tmp_path):
    sys.path.insert(0, str(ROOT / "tools" / "bench"))
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    import make_rendered_sequence
    from bench_tracking_davis import cmocap_tracker
    from contour_mocap import cmocap

    make_rendered_sequence.make_sequence("horse", tmp_path, frames=50, size=(640, 360))
    result = cp.run(cmocap_tracker(cmocap, cmocap.TrackSettings(), {}), str(tmp_path), key_every=0)
    assert result["frames_scored"] == 49
    assert result["mean_F"] >= 0.85, result["mean_F"]
    assert result["min_F"] >= 0.70, result["min_F"]
