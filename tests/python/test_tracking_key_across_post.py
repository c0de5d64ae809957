"""A key drawn across something in front of the animal: DAVIS horsejump-high with a post 8 % of the width wide
passing in front (tools/bench/bench_tracking_davis.py --perturb occlude), one key at frame 25 where the post
covers the horse's front, drawn round the whole horse across the post (the outline of the unoccluded mask, as
an artist keeps the animal one contour). The colours at the key are the mean of its own and those learned at
the start, so the frames after it are tracked nearly as well as with no key: 0.800 against 0.845 (when the key
taught its colours alone, 0.718: docs/benchmarks.md, "Keys drawn across something in front"; the run with no
key gained from the coarse match of fast motion, 0.813 before it, while the run with the key is unchanged).
Skipped without ../shared.
"""
import sys

import numpy as np
import pytest

from conftest import ROOT, SHARED

DAVIS = SHARED / "data" / "davis" / "horsejump-high"
pytestmark = pytest.mark.skipif(not (SHARED / "eval" / "contour_protocol.py").exists() or not DAVIS.is_dir(),
                                reason="needs ../shared (the protocol and the DAVIS clip)")


def test_frames_after_a_key_drawn_across_a_post_are_not_made_worse(tmp_path):
    sys.path.insert(0, str(ROOT / "tools" / "bench"))
    sys.path.insert(0, str(SHARED / "eval"))
    import contour_protocol as cp
    import cv2
    from bench_tracking_davis import perturbed_sequence
    from contour_mocap import cmocap

    seq = perturbed_sequence(str(DAVIS), "occlude", str(tmp_path), occluder=0.08)
    paths, masks = cp.load_sequence(seq)
    _, whole = cp.load_sequence(str(DAVIS))
    frames = cmocap.InMemoryFrames([cv2.imread(p) for p in paths])
    start = cp.initial_contour(masks[0]).astype(np.float64)
    key = cp.initial_contour(whole[25]).astype(np.float64)
    plain, _, _ = cmocap.track_contour(frames, 0, start, 49)
    keyed, _, _ = cmocap.track_contour(frames, 0, start, 49, keys={25: key})
    np.testing.assert_array_equal(keyed[25], key)  # the key is returned as given

    def after_key(points):
        return float(np.mean([cp.score_frame(points[f], masks[f])[0] for f in range(26, 50)]))

    assert after_key(keyed) >= 0.77, after_key(keyed)
    assert after_key(keyed) >= after_key(plain) - 0.06, (after_key(keyed), after_key(plain))
