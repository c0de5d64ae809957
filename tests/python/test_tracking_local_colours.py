"""Local colours from Python: a dark leg that the whole object's colours judge as the dark background behind
the body's back is kept when each part is judged by its own colours (TrackSettings.local_colours)."""
import numpy as np

from contour_mocap import cmocap


def scene():
    """A brown noisy body (x 60..220, y 60..140) with a dark leg (x 100..124, y 140..195) on sand, under a dark
    band 10..24 px above the body."""
    rng = np.random.default_rng(3)
    img = np.empty((230, 280, 3), np.float64)
    img[:] = (150, 175, 200)
    img[36:50, 40:240] = (40, 40, 45)
    img[60:141, 60:221] = (40, 70, 150)
    img[140:196, 100:125] = (40, 40, 45)
    img += rng.normal(0.0, 8.0, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def outline(n=160):
    corners = np.array([[60, 60], [220, 60], [220, 140], [124, 140], [124, 195], [100, 195], [100, 140], [60, 140]],
                       np.float64)
    return cmocap.resample_contour(corners, n, closed=True)


def test_local_colours_default_is_on():
    s = cmocap.TrackSettings()
    assert s.local_colours is True
    s.local_colours = False
    assert s.local_colours is False


def test_the_leg_is_kept_only_with_local_colours():
    frame = scene()
    lowest = {}
    for local in (True, False):
        s = cmocap.TrackSettings()
        s.local_colours = local
        s.min_working_size = 0  # the scene's own pixels, which its leg and bands were drawn for
        pts, _, _ = cmocap.track_contour([frame] * 4, 0, outline(), 3, settings=s)
        lowest[local] = pts[3][:, 1].max()
    assert abs(lowest[True] - 195.0) < 3.0
    assert lowest[False] < 185.0
