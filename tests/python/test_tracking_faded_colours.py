"""Faded colours from Python: a disc that differs from the ground only by a faint hue (within one histogram cell
per channel) moves over 8 frames under a still grey texture, so that only its colour tells where it went: it is
held on its outline when the colours are stretched away from grey (TrackSettings.stretch_colours), and left
behind without."""
import numpy as np

from contour_mocap import cmocap

CENTRE, RADIUS, STEP = np.array([90.0, 100.0]), 45.0, np.array([4.0, 1.0])


def frames(count=8):
    """A greyish ground (BGR 115, 122, 116) and a disc (123, 118, 121) of the same grey (OpenCV's weights), its
    rim blended over 8 px, under one still grey texture of +-3 levels: every pixel of both stays in the cell
    (7, 7, 7), so the colours as they are cannot tell them apart. The disc moves STEP px per frame."""
    rng = np.random.default_rng(5)
    h, w = 200, 240
    shade = np.clip(rng.normal(0.0, 1.0, (h, w, 1)), -3.0, 3.0)
    y, x = np.mgrid[0:h, 0:w]
    out = []
    for t in range(count):
        r = np.hypot(x - (CENTRE[0] + t * STEP[0]), y - (CENTRE[1] + t * STEP[1]))
        inside = np.clip((RADIUS + 4.0 - r) / 8.0, 0.0, 1.0)[..., None]
        img = inside * np.array([123.0, 118.0, 121.0]) + (1.0 - inside) * np.array([115.0, 122.0, 116.0])
        out.append(np.clip(np.round(img + shade), 0, 255).astype(np.uint8))
    return out


def radial_error(points, t):
    return np.abs(np.linalg.norm(points - (CENTRE + t * STEP), axis=1) - RADIUS)


def test_stretch_colours_default_is_on():
    s = cmocap.TrackSettings()
    assert s.stretch_colours is True
    s.stretch_colours = False
    assert s.stretch_colours is False


def test_a_faded_disc_is_held_only_with_its_colours_stretched():
    clip = frames()
    a = np.linspace(0.0, 2.0 * np.pi, 72, endpoint=False)
    start = CENTRE + RADIUS * np.stack([np.cos(a), np.sin(a)], 1)
    errors = {}
    for stretch in (True, False):
        s = cmocap.TrackSettings()
        s.stretch_colours = stretch
        pts, _, _ = cmocap.track_contour(clip, 0, start, len(clip) - 1, settings=s)
        errors[stretch] = [float(radial_error(pts[t], t).mean()) for t in range(1, len(clip))]
    assert max(errors[True]) < 2.0, errors[True]  # within the rim's blend
    assert errors[False][-1] > 8.0, errors[False]  # the disc moved 29 px
