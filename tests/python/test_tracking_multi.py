"""cmocap.track_contours and cmocap.FrameTracker: several contours tracked together give exactly what each
gives tracked alone with track_contour (two ways of computing the same thing), and bad input raises."""
import numpy as np
import pytest

from contour_mocap import cmocap
from test_tracking import square_points, square_scene


def open_edge():
    # Along the moving square's top edge at frame 0.
    return np.array([[45.0, 30.0], [60.0, 30.0], [75.0, 30.0]])


def jobs():
    fast = cmocap.TrackSettings()
    fast.segment = False
    return [
        dict(points=square_points(0), start_frame=0, end_frame=5, keys={3: square_points(3)}),
        dict(points=square_points(5), start_frame=5, end_frame=1, settings=fast),
        dict(points=open_edge(), start_frame=0, end_frame=4, closed=False),
    ]


def alone(frames, job):
    return cmocap.track_contour(frames, job["start_frame"], job["points"], job["end_frame"], keys=job.get("keys"),
                                closed=job.get("closed", True), settings=job.get("settings"))


@pytest.mark.parametrize("threads", [1, 2])
def test_track_contours_equals_each_contour_tracked_alone(threads):
    frames = cmocap.InMemoryFrames(square_scene())
    before = cmocap.get_num_threads()
    cmocap.set_num_threads(threads)
    try:
        together = cmocap.track_contours(frames, jobs())
    finally:
        cmocap.set_num_threads(before)
    assert len(together) == 3
    for job, got in zip(jobs(), together):
        expected = alone(frames, job)
        for a, b in zip(got, expected):
            np.testing.assert_array_equal(a, b)
    assert together[1][0].shape == (5, 8, 2)  # backward 5..1
    np.testing.assert_array_equal(together[0][0][3], square_points(3))  # the key, as given


def test_frame_tracker_gives_track_contour_frame_by_frame_and_takes_corrections():
    frames = square_scene()
    tracker = cmocap.FrameTracker(frames, 0, 5, [dict(points=square_points(0)), dict(points=open_edge(), closed=False)])
    assert (tracker.start_frame, tracker.end_frame, tracker.frame, tracker.done, len(tracker)) == (0, 5, 0, False, 2)
    steps = []
    while not tracker.done:
        steps.append(tracker.advance())
        assert tracker.frame == len(steps)
    expected = alone(frames, dict(points=square_points(0), start_frame=0, end_frame=5))
    for f, step in enumerate(steps, start=1):
        points, confidence, outside = step[0]
        np.testing.assert_array_equal(points, expected[0][f])
        assert confidence == expected[1][f]
        np.testing.assert_array_equal(outside, expected[2][f])
    with pytest.raises(IndexError):
        tracker.advance()

    # In the clip's own pixels: scaled up, the colours a correction learns (blended with the start's) differ
    # from the start's in their last bits, and tracking on from it is no longer exactly a new track from there.
    own = cmocap.TrackSettings()
    own.min_working_size = 0
    corrected = cmocap.FrameTracker(frames, 0, 5, [dict(points=square_points(0), settings=own)])
    corrected.advance()
    corrected.set_points(0, square_points(1))
    np.testing.assert_array_equal(corrected.points(0), square_points(1))
    rest = [corrected.advance()[0][0] for _ in range(4)]
    restarted = alone(frames, dict(points=square_points(1), start_frame=1, end_frame=5, settings=own))
    np.testing.assert_array_equal(np.array(rest), restarted[0][1:])


def test_bad_input_raises_and_changes_nothing():
    frames = cmocap.InMemoryFrames(square_scene())
    good = dict(points=square_points(0), start_frame=0, end_frame=5)
    with pytest.raises(IndexError):
        cmocap.track_contours(frames, [good, dict(good, end_frame=9)])
    with pytest.raises(ValueError, match="unknown field 'clossed'"):
        cmocap.track_contours(frames, [dict(good, clossed=False)])
    with pytest.raises(ValueError, match="start_frame"):
        cmocap.track_contours(frames, [dict(points=square_points(0))])
    with pytest.raises(ValueError):
        cmocap.track_contours(frames, [dict(good, points=np.full((8, 2), np.nan))])
    with pytest.raises(ValueError):
        cmocap.track_contours(frames, [dict(good, keys={2: square_points(2, n=9)})])
    with pytest.raises(TypeError):
        cmocap.track_contours(frames, [square_points(0)])
    with pytest.raises(TypeError):
        cmocap.track_contours(frames, "contours")
    assert cmocap.track_contours(frames, []) == []

    with pytest.raises(IndexError):
        cmocap.FrameTracker(frames, 0, 6, [dict(points=square_points(0))])
    with pytest.raises(ValueError):
        cmocap.FrameTracker(frames, 0, 5, [])
    with pytest.raises(ValueError):
        cmocap.FrameTracker(frames, 0, 5, [dict(points=np.zeros((2, 2)))])  # closed needs 3 points
    with pytest.raises(ValueError):
        cmocap.FrameTracker(frames, 0, 5, [dict(points=square_points(0), settings=None, start_frame=0)])
    tracker = cmocap.FrameTracker(frames, 0, 5, [dict(points=square_points(0))])
    with pytest.raises(IndexError):
        tracker.set_points(1, square_points(0))
    with pytest.raises(ValueError):
        tracker.set_points(0, square_points(0, n=9))
    with pytest.raises(ValueError):
        tracker.set_points(0, np.array([[0.0, np.inf], [1, 1], [2, 0]]))
    np.testing.assert_array_equal(tracker.points(0), square_points(0))
    assert tracker.frame == 0


def top_edge(t, n=6):
    """The moving square's top edge at frame t, as an open contour."""
    x, y = 40 + 2.0 * t, 30 + 1.0 * t
    return cmocap.resample_contour(np.array([[x + 5, y], [x + 34, y]]), n, closed=False)


def test_a_follower_rides_on_the_contour_it_follows_with_and_without_keys():
    frames = cmocap.InMemoryFrames(square_scene())
    square = dict(points=square_points(0), start_frame=0, end_frame=5)
    edge = dict(points=top_edge(0), start_frame=0, end_frame=5, closed=False, follow=0)
    for keyed in (False, True):
        if keyed:  # keys on both: the legs back from the keys are carried too
            square = dict(square, keys={4: square_points(4)})
            edge = dict(edge, keys={3: top_edge(3)})
        whole, piece = cmocap.track_contours(frames, [square, edge])
        for t in range(6):
            np.testing.assert_allclose(piece[0][t], top_edge(t), atol=1.5, err_msg=f"keys {keyed}, frame {t}")
        if keyed:
            np.testing.assert_array_equal(piece[0][3], top_edge(3))  # its own key, as given
    tracker = cmocap.FrameTracker(frames, 0, 5, [dict(points=top_edge(0), closed=False, follow=1),
                                                 dict(points=square_points(0))])
    while not tracker.done:
        tracker.advance()
    np.testing.assert_allclose(tracker.points(0), top_edge(5), atol=1.5)


def test_a_bad_follow_raises():
    frames = cmocap.InMemoryFrames(square_scene())
    good = dict(points=square_points(0), start_frame=0, end_frame=5)
    for follow, error in ((1, ValueError), (0, ValueError), (-1, ValueError), ("0", TypeError), (True, TypeError)):
        with pytest.raises(error, match="follow"):
            cmocap.track_contours(frames, [dict(good, follow=follow)])
    with pytest.raises(ValueError, match="follows contour 1, which itself follows"):
        cmocap.track_contours(frames, [good, dict(good, follow=0), dict(good, follow=1)])
    with pytest.raises(ValueError, match="follow"):
        cmocap.FrameTracker(frames, 0, 5, [dict(points=square_points(0), follow=3)])
    assert len(cmocap.track_contours(frames, [dict(good, follow=None)])) == 1
