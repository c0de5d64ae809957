"""Region growth from Python: a start contour that misses a thin leg of its object gets it back."""
import numpy as np

from contour_mocap import cmocap


def leg_scene():
    """A reddish noisy ellipse with a 12 px wide leg reaching 50 px below it, on a yellowish noisy background."""
    rng = np.random.default_rng(7)
    h, w = 230, 260
    img = np.empty((h, w, 3), np.float64)
    img[:] = (170, 160, 60)
    yy, xx = np.mgrid[0:h, 0:w]
    body = ((xx - 120) / 60.0) ** 2 + ((yy - 90) / 40.0) ** 2 <= 1.0
    leg = (xx >= 150) & (xx < 162) & (yy >= 100) & (yy <= 180)
    img[body | leg] = (40, 70, 190)
    img += rng.normal(0.0, 12.0, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def ellipse_points(n=80):
    a = 2 * np.pi * np.arange(n) / n
    return np.stack([120 + 60 * np.cos(a), 90 + 40 * np.sin(a)], 1)


def test_growth_settings_have_documented_defaults():
    s = cmocap.TrackSettings()
    assert (s.grow_reach, s.grow_threshold, s.grow_min_area, s.grow_every_frame) == (0.1, 1.0, 0.01, True)
    assert s.reacquire_ratio == 0.8
    assert s.reacquire_frames == 30


def test_tracking_recovers_the_leg_only_with_growth():
    frame = leg_scene()
    s = cmocap.TrackSettings()
    s.grow_reach = 0.5  # of the 144 px diagonal: the whole leg at the start frame
    pts, _, _ = cmocap.track_contour([frame] * 3, 0, ellipse_points(), 2, settings=s)
    np.testing.assert_array_equal(pts[0], ellipse_points())  # the start is returned as given
    assert abs(pts[2][:, 1].max() - 180.0) < 3.0
    assert pts[2].shape == (80, 2)
    s.grow_reach = 0.0
    plain, _, _ = cmocap.track_contour([frame] * 3, 0, ellipse_points(), 2, settings=s)
    assert plain[2][:, 1].max() < 146.0
