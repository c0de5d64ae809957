"""cmocap.track_contour / track_step and the contour helpers from Python, with known answers."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ADDON_STAGE
from contour_mocap import cmocap


def textured(shape, mean, seed):
    rng = np.random.default_rng(seed)
    noise = rng.normal(0.0, 1.0, shape + (3,))
    # A cheap blur so that the texture has corners at a few pixels' scale.
    for axis in (0, 1):
        noise = (noise + np.roll(noise, 1, axis) + np.roll(noise, -1, axis)) / 3.0
    return np.clip(np.asarray(mean) + 60.0 * noise, 0, 255).astype(np.uint8)


def square_scene(count=6, step=(2.0, 1.0)):
    """A textured square moving by `step` px per frame over a differently coloured textured background."""
    frames = []
    skin = textured((40, 40), (40, 70, 190), 1)
    for t in range(count):
        img = textured((120, 160), (170, 160, 60), 2)
        x, y = 40 + int(step[0] * t), 30 + int(step[1] * t)
        img[y:y + 40, x:x + 40] = skin
        frames.append(img)
    return frames


def subpixel_settings():
    """As in the native disc test: small LK window, segmentation only beyond its pixel precision, no snake."""
    s = cmocap.TrackSettings()
    s.lk_window, s.segment_tolerance, s.snake = 11, 1.0, False
    return s


def square_points(t, step=(2.0, 1.0), n=8):
    x, y = 40 + step[0] * t, 30 + step[1] * t
    corners = np.array([[x, y], [x + 39, y], [x + 39, y + 39], [x, y + 39]], float)
    return cmocap.resample_contour(corners, n, closed=True)


def test_track_contour_follows_a_moving_square_forward_and_backward():
    frames = square_scene()
    pts, conf, outside = cmocap.track_contour(frames, 0, square_points(0), 5, settings=subpixel_settings())
    assert pts.shape == (6, 8, 2) and conf.shape == (6,) and outside.shape == (6, 8)
    np.testing.assert_allclose(pts[0], square_points(0))
    np.testing.assert_allclose(pts[5], square_points(5), atol=1.5)
    assert not outside.any() and ((0 <= conf) & (conf <= 1)).all()
    back, _, _ = cmocap.track_contour(cmocap.InMemoryFrames(frames), 5, square_points(5), 2,
                                     settings=subpixel_settings())
    assert back.shape == (4, 8, 2)
    np.testing.assert_allclose(back[-1], square_points(2), atol=1.5)


def test_keys_are_returned_as_given_and_step_matches_range():
    frames = square_scene()
    key = square_points(3)
    pts, conf, _ = cmocap.track_contour(frames, 0, square_points(0), 5, keys={3: key})
    np.testing.assert_array_equal(pts[3], key)
    assert conf[3] == 1.0
    one, c, out = cmocap.track_step(frames, 0, 1, square_points(0), settings=subpixel_settings())
    np.testing.assert_allclose(one, square_points(1), atol=1.5)
    assert 0.0 <= c <= 1.0 and out.shape == (8,)


def test_progress_is_told_every_frame_and_stopping_keeps_what_is_final():
    frames = cmocap.InMemoryFrames(square_scene())
    keys = {3: square_points(3)}
    calls = []
    full = cmocap.track_contour(frames, 0, square_points(0), 5, keys=keys, progress=lambda d, t: calls.append((d, t)))
    # Frames 1..3 tracked back from the key, then 1..5 forward.
    assert calls == [(d, 8) for d in range(1, 9)]
    pts, conf, out = cmocap.track_contour(frames, 0, square_points(0), 5, keys=keys, progress=lambda d, t: d < 5)
    assert pts.shape == (3, 8, 2) and conf.shape == (3,) and out.shape == (3, 8)
    np.testing.assert_array_equal(pts, full[0][:3])
    np.testing.assert_array_equal(conf, full[1][:3])
    together = cmocap.track_contours(frames, [dict(points=square_points(0), start_frame=0, end_frame=5)],
                                     progress=lambda d, t: d < 2)
    assert together[0][0].shape == (3, 8, 2)


def test_a_movie_cut_short_stops_tracking_there_and_the_error_keeps_what_was_tracked(tmp_path):
    # A real H.264 movie of the moving square, its index up front (faststart) and its last 40 % cut off, as a
    # file still being copied: the frames past the cut cannot be decoded.
    count = 30
    for t, frame in enumerate(square_scene(count, step=(1.0, 0.5))):
        cmocap.write_image(str(tmp_path / f"{t:03d}.png"), frame)
    movie = tmp_path / "clip.mp4"
    subprocess.run(["ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", "25", "-i", str(tmp_path / "%03d.png"),
                    "-c:v", "libx264", "-crf", "12", "-pix_fmt", "yuv420p", "-movflags", "+faststart", str(movie)],
                   check=True)
    data = movie.read_bytes()
    cut = tmp_path / "cut.mp4"
    cut.write_bytes(data[:len(data) * 6 // 10])
    start = square_points(0, step=(1.0, 0.5))
    with pytest.raises(IndexError, match="frame") as caught:
        cmocap.track_contour(cmocap.VideoFrames(str(cut)), 0, start, count - 1)
    points, confidence, outside = caught.value.results
    reached = len(points)
    assert 2 < reached < count and confidence.shape == (reached,) and outside.shape == (reached, 8)
    # What tracking the whole movie only that far gives.
    whole = cmocap.track_contour(cmocap.VideoFrames(str(movie)), 0, start, reached - 1)
    np.testing.assert_array_equal(points, whole[0])
    with pytest.raises(IndexError) as caught:
        cmocap.track_contours(cmocap.VideoFrames(str(cut)), [dict(points=start, start_frame=0, end_frame=count - 1)])
    np.testing.assert_array_equal(caught.value.results[0][0], whole[0])
    # Frame by frame, the frame past the cut raises and the tracker stays where it was, as often as asked.
    tracker = cmocap.FrameTracker(cmocap.VideoFrames(str(cut)), 0, count - 1, [dict(points=start)])
    for _ in range(reached - 1):
        tracker.advance()
    for _ in range(2):
        with pytest.raises(IndexError):
            tracker.advance()
        assert tracker.frame == reached - 1
        np.testing.assert_array_equal(tracker.points(0), whole[0][-1])


def test_progress_errors_reach_the_caller():
    frames = square_scene()
    with pytest.raises(ZeroDivisionError):
        cmocap.track_contour(frames, 0, square_points(0), 5, progress=lambda d, t: 1 / 0)
    with pytest.raises(TypeError, match="progress must be callable"):
        cmocap.track_contour(frames, 0, square_points(0), 5, progress=3)


CTRL_C_SCRIPT = """
import signal, sys, time
import numpy as np
# Python leaves Ctrl-C ignored when it started ignored (a job started in the background by a script): here it
# must raise KeyboardInterrupt, as in a terminal.
signal.signal(signal.SIGINT, signal.default_int_handler)
from contour_mocap import cmocap
texture = np.random.default_rng(1).integers(150, 255, (40, 40, 3)).astype(np.uint8)
frames = []
for i in range(800):
    frame = np.full((120, 160, 3), 30, np.uint8)
    x = 60 + int(round(20 * np.sin(i / 10)))
    frame[40:80, x:x + 40] = texture
    frames.append(frame)
box = np.array([[60, 40], [99, 40], [99, 79], [60, 79]], float)
interrupt = sys.argv[1] == "interrupt"
print("tracking", flush=True)
t0 = time.perf_counter()
try:
    cmocap.track_contour(frames, 0, box, 799)
    print("done", time.perf_counter() - t0, flush=True)
except KeyboardInterrupt:
    print("interrupted", time.perf_counter() - t0, flush=True)
"""


def test_ctrl_c_stops_a_long_call_without_progress():
    # The same call run to its end, then interrupted a fifth of the way (as long as the run took): it must
    # stop long before it would have ended.
    env = dict(os.environ, PYTHONPATH=str(ADDON_STAGE))
    whole = subprocess.run([sys.executable, "-c", CTRL_C_SCRIPT, "whole"], capture_output=True, text=True, env=env)
    word, seconds = whole.stdout.split()[-2:]
    assert word == "done"
    run = subprocess.Popen([sys.executable, "-c", CTRL_C_SCRIPT, "interrupt"], stdout=subprocess.PIPE, text=True,
                           env=env)
    assert run.stdout.readline() == "tracking\n"
    time.sleep(float(seconds) / 5)
    run.send_signal(signal.SIGINT)
    word, took = run.stdout.read().split()
    run.wait()
    assert word == "interrupted" and float(took) < 0.6 * float(seconds), (took, seconds)


def test_extrapolation_and_interpolation_are_exact_on_linear_motion():
    a, b = square_points(1), square_points(2)
    np.testing.assert_allclose(cmocap.extrapolate_contour(a, 1, b, 2, 5), square_points(5), atol=1e-12)
    np.testing.assert_allclose(cmocap.interpolate_contour(square_points(0), 0, square_points(4), 4, 3),
                               square_points(3), atol=1e-12)


def test_gravity_pulls_a_free_open_contour_on_a_flat_image():
    s = cmocap.SnakeSettings()
    s.gravity = (0.0, 0.25)
    s.iterations = 8
    line = np.array([[10.0, 10.0], [20.0, 12.0], [30.0, 11.0]])
    moved = cmocap.relax_snake(line, np.full((50, 50), 128, np.uint8), closed=False, settings=s)
    np.testing.assert_allclose(moved, line + [0.0, 2.0], atol=1e-9)


def test_settings_have_documented_defaults_and_are_used():
    s = cmocap.TrackSettings()
    assert s.segment and s.predict_motion and s.lk_window == 11
    assert "px" in cmocap.TrackSettings.segment_band.__doc__
    snake = s.snake_settings
    snake.iterations = 3
    s.snake_settings = snake
    assert s.snake_settings.iterations == 3
    with pytest.raises(ValueError, match="gravity"):
        snake.gravity = (1.0,)


def test_large_frames_are_tracked_at_the_working_size_and_answered_in_clip_pixels():
    # The square scene upscaled 4x (640x480): at working_size 160 the tracker sees the original scene.
    import cv2
    frames = [cv2.resize(f, (640, 480), interpolation=cv2.INTER_NEAREST) for f in square_scene()]
    clip = (square_points(0) + 0.5) * 4.0 - 0.5  # pixel centres kept aligned
    s = subpixel_settings()
    assert s.working_size == 960 and "px" in cmocap.TrackSettings.working_size.__doc__
    s.working_size = 160
    pts, _, outside = cmocap.track_contour(frames, 0, clip, 5, settings=s)
    np.testing.assert_allclose(pts[0], clip)
    np.testing.assert_allclose(pts[5], (square_points(5) + 0.5) * 4.0 - 0.5, atol=4 * 1.5)
    assert not outside.any()


def test_small_frames_scaled_up_are_refined_on_the_scaled_image_and_move_by_their_own_pixels():
    # A 160x120 scene with min_working_size 640 (scaled up 4x, bilinear, inside the tracker). Two ways to the
    # same result each: the refinement (motion prediction off) works on the same image as the scene scaled up
    # 4x beforehand and tracked as it is; the motion prediction (alone) works on the scene's own pixels, as
    # tracking it unscaled does. Results in each clip's pixels.
    import cv2
    small = square_scene()
    large = [cv2.resize(f, (640, 480), interpolation=cv2.INTER_LINEAR) for f in small]
    s = cmocap.TrackSettings()
    assert s.min_working_size == 854 and "px" in cmocap.TrackSettings.min_working_size.__doc__
    s.min_working_size = 640
    s.predict_motion = False
    plain = cmocap.TrackSettings()
    plain.predict_motion = False
    plain.min_working_size = 0  # the clip's own pixels
    pts_small, conf_small, _ = cmocap.track_contour(small, 0, square_points(0), 5, settings=s)
    pts_large, conf_large, _ = cmocap.track_contour(large, 0, (square_points(0) + 0.5) * 4.0 - 0.5, 5, settings=plain)
    np.testing.assert_allclose((pts_small + 0.5) * 4.0 - 0.5, pts_large, atol=1e-6)
    np.testing.assert_allclose(conf_small, conf_large, atol=1e-9)
    # And it is not what the scene's own pixels give.
    pts_own, _, _ = cmocap.track_contour(small, 0, square_points(0), 5, settings=plain)
    assert np.abs(pts_own - pts_small).max() > 0.05

    motion_only = cmocap.TrackSettings()
    motion_only.segment = motion_only.snake = False
    motion_only.min_working_size = 0
    pts_own, _, _ = cmocap.track_contour(small, 0, square_points(0), 5, settings=motion_only)
    motion_only.min_working_size = 640
    pts_up, _, _ = cmocap.track_contour(small, 0, square_points(0), 5, settings=motion_only)
    np.testing.assert_allclose(pts_up, pts_own, atol=1e-6)
    assert np.abs(pts_own[5] - pts_own[0]).max() > 5.0  # the square moved, and the prediction with it


def test_a_contour_of_a_few_points_is_tracked_with_points_between_and_returned_with_its_own():
    # The square's 4 corners, 39 px apart: with max_spacing 5 the tracker works on 32 points, gives back 4.
    frames = square_scene()
    corners = square_points(0, n=4)
    s = subpixel_settings()
    assert s.max_spacing == 0.0 and "px" in cmocap.TrackSettings.max_spacing.__doc__
    s.max_spacing = 5.0
    pts, _, outside = cmocap.track_contour(frames, 0, corners, 5, keys={3: square_points(3, n=4)}, settings=s)
    assert pts.shape == (6, 4, 2) and outside.shape == (6, 4)
    np.testing.assert_array_equal(pts[0], corners)
    np.testing.assert_array_equal(pts[3], square_points(3, n=4))
    np.testing.assert_allclose(pts[5], square_points(5, n=4), atol=2.0)
    one, _, _ = cmocap.track_step(frames, 0, 1, corners, settings=s)
    assert one.shape == (4, 2)
    np.testing.assert_allclose(one, square_points(1, n=4), atol=2.0)


def test_points_leaving_the_image_are_flagged_not_an_error():
    frames = [np.full((40, 50, 3), 90, np.uint8)] * 2
    tri = np.array([[-4.0, 5.0], [20.0, 5.0], [10.0, 45.0]])
    pts, _, outside = cmocap.track_contour(frames, 0, tri, 1)
    assert outside[0].tolist() == [True, False, True]
    np.testing.assert_array_equal(pts[0], tri)  # the start as given
    # Tracked points that left the image come back on its border (nearest pixel centre), still flagged.
    assert outside[1].tolist() == [True, False, True]
    assert pts[1][0][0] == 0.0 and pts[1][2][1] == 39.0
    assert np.all((pts[1] >= 0) & (pts[1] <= [49, 39]))


def test_bad_input_raises_the_documented_errors():
    frames = square_scene(3)
    p = square_points(0)
    with pytest.raises(IndexError, match="end frame 3 is outside"):
        cmocap.track_contour(frames, 0, p, 3)
    with pytest.raises(IndexError):
        cmocap.track_step(frames, -1, 0, p)
    with pytest.raises(ValueError, match="at least 3 points"):
        cmocap.track_contour(frames, 0, p[:2], 2)
    with pytest.raises(ValueError, match="not finite"):
        cmocap.track_contour(frames, 0, np.where(np.arange(16).reshape(8, 2) == 3, np.nan, p), 2)
    with pytest.raises(ValueError, match=r"shape \(N, 2\)"):
        cmocap.track_contour(frames, 0, np.zeros((8, 3)), 2)
    with pytest.raises(ValueError, match="key at frame 1 has 4 points"):
        cmocap.track_contour(frames, 0, p, 2, keys={1: p[:4]})
    with pytest.raises(ValueError, match="outside the tracked range"):
        cmocap.track_contour(frames, 0, p, 1, keys={2: p})
    with pytest.raises(TypeError):
        cmocap.track_contour("frames", 0, p, 1)
    with pytest.raises(TypeError, match="real numbers"):
        cmocap.track_contour(frames, 0, np.array([["a", "b"]] * 8), 1)
    with pytest.raises(TypeError, match="keys must be a dict"):
        cmocap.track_contour(frames, 0, p, 1, keys=[p])
    with pytest.raises(ValueError, match="previous contour has"):
        cmocap.track_step(frames, 0, 1, p, previous=p[:5])


def test_settings_outside_their_range_are_refused_by_name_before_tracking():
    frames = square_scene(3)
    p = square_points(0)
    bad = cmocap.TrackSettings()
    bad.lk_window = -5  # OpenCV's LK asserted on it inside the first step
    message = r"settings\.lk_window must be between 3 and 255 \(got -5\)"
    with pytest.raises(ValueError, match=message):
        cmocap.track_contour(frames, 0, p, 2, settings=bad)
    with pytest.raises(ValueError, match=message):
        cmocap.track_step(frames, 0, 1, p, settings=bad)
    with pytest.raises(ValueError, match="contour 1: " + message):
        cmocap.track_contours(frames, [dict(points=p, start_frame=0, end_frame=2),
                                       dict(points=p, start_frame=0, end_frame=2, settings=bad)])
    with pytest.raises(ValueError, match=message):
        cmocap.FrameTracker(frames, 0, 2, [dict(points=p, settings=bad)])
    snake = cmocap.TrackSettings().snake_settings
    snake.step = float("nan")  # was reported as "point 0 is not finite"
    nan_step = cmocap.TrackSettings()
    nan_step.snake_settings = snake
    with pytest.raises(ValueError, match=r"settings\.snake_settings\.step must be above 0"):
        cmocap.track_contour(frames, 0, p, 2, settings=nan_step)
