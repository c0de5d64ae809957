"""The two refinements of closed contours (boundary search, GrabCut) from Python, with known answers."""
import numpy as np
import pytest

from contour_mocap import cmocap

from test_tracking import square_points, square_scene, subpixel_settings


def test_boundary_search_settings_have_documented_defaults():
    s = cmocap.TrackSettings()
    assert s.graph_cut is False
    assert (s.search_range, s.search_refine_range, s.search_refine_passes) == (15.0, 5.0, 2)
    assert (s.search_edge_weight, s.search_edge_contrast) == (3.0, 40.0)
    assert (s.search_prior_weight, s.search_smoothness, s.search_depth) == (0.02, 0.3, 12.0)
    assert (s.colour_band, s.background_update) == (25.0, 0.5)


@pytest.mark.parametrize("graph_cut", [False, True])
def test_both_refinements_follow_a_moving_square(graph_cut):
    s = subpixel_settings()
    s.graph_cut = graph_cut
    pts, _, _ = cmocap.track_contour(square_scene(), 0, square_points(0, n=24), 5, settings=s)
    np.testing.assert_allclose(pts[5], square_points(5, n=24), atol=1.5)


def distance_to_square(points, t, step=(2.0, 1.0)):
    """Each point's distance to the outline of the square at frame t (see square_scene)."""
    x0, y0 = 40 + step[0] * t, 30 + step[1] * t
    x1, y1 = x0 + 39, y0 + 39
    dx = np.maximum(np.maximum(x0 - points[:, 0], points[:, 0] - x1), 0)
    dy = np.maximum(np.maximum(y0 - points[:, 1], points[:, 1] - y1), 0)
    outside = np.hypot(dx, dy)
    inside = np.minimum.reduce([points[:, 0] - x0, x1 - points[:, 0], points[:, 1] - y0, y1 - points[:, 1]])
    return np.where(outside > 0, outside, np.abs(inside))


def test_boundary_search_recovers_a_bad_prediction():
    # No motion prediction: only the refinement pulls the contour onto the square moving 2 px right, 1 px down
    # per frame (it works along the normals: points may slide along the outline, not off it).
    s = cmocap.TrackSettings()
    s.predict_motion, s.snake = False, False
    pts, _, _ = cmocap.track_contour(square_scene(), 0, square_points(0, n=24), 3, settings=s)
    assert distance_to_square(pts[3], 3).max() < 1.5
    s.segment = False  # without it the contour stays behind
    stuck, _, _ = cmocap.track_contour(square_scene(), 0, square_points(0, n=24), 3, settings=s)
    assert distance_to_square(stuck[3], 3).max() > 2.5


@pytest.mark.parametrize("graph_cut", [False, True])
def test_a_well_tracked_square_is_confident_with_either_refinement(graph_cut):
    # GrabCut learns no colour table, so the colour fit (half of a closed contour's confidence with the
    # boundary search) is left out there instead of counting as 0.
    s = subpixel_settings()
    s.graph_cut = graph_cut
    _, confidence, _ = cmocap.track_contour(square_scene(), 0, square_points(0, n=24), 5, settings=s)
    assert confidence[1:].min() > 0.6, confidence
