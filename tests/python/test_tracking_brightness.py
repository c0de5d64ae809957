"""Brightness following from Python: the setting's default, and a flickering clip tracked with it on and off."""
import numpy as np

from contour_mocap import cmocap


def disc_clip(gains):
    """A noisy bluish-grey disc moving 2 px a frame over the same hue 1.35x as bright, each frame scaled by
    its gain (clipped as a camera does)."""
    rng = np.random.default_rng(3)
    h, w = 180, 240
    yy, xx = np.mgrid[0:h, 0:w]
    skin = rng.normal(0.0, 8.0, (h, w, 3))
    ground = np.array((108, 122, 135), np.float64) + rng.normal(0.0, 8.0, (h, w, 3))
    frames = []
    for k, g in enumerate(gains):
        img = ground.copy()
        disc = (xx - 90 - 2 * k) ** 2 + (yy - 80) ** 2 <= 40 ** 2
        img[disc] = np.array((80, 90, 100)) + np.roll(skin, 2 * k, axis=1)[disc]
        frames.append(np.clip(img * g, 0, 255).astype(np.uint8))
    return frames


def test_follow_brightness_default_is_on():
    s = cmocap.TrackSettings()
    assert s.follow_brightness is True
    s.follow_brightness = False
    assert s.follow_brightness is False


def test_flicker_is_followed_only_with_the_setting():
    gains = [1.0, 1.3, 0.8, 1.35, 0.85, 1.3, 1.35, 0.9]
    frames = disc_clip(gains)
    a = 2 * np.pi * np.arange(60) / 60
    start = np.stack([90 + 40 * np.cos(a), 80 + 40 * np.sin(a)], 1)
    last = len(gains) - 1
    truth = np.array([90 + 2 * last, 80.0])

    def radius_error(follow):
        s = cmocap.TrackSettings()
        s.follow_brightness = follow
        pts, _, _ = cmocap.track_contour(frames, 0, start, last, settings=s)
        return np.abs(np.linalg.norm(pts[last] - truth, axis=1) - 40.0).max()

    assert radius_error(True) < 4.0
    assert radius_error(False) > radius_error(True) + 4.0
