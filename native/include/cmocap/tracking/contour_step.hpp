#pragma once
// One contour's state while it is tracked through a run of frames, and its step from one frame to the next
// on the frames' shared data. Steps of different contours are independent: they may run in parallel.

#include <optional>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/segment.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "cmocap/tracking/side_colours.hpp"
#include "cmocap/tracking/snake.hpp"
#include "cmocap/tracking/tracker.hpp"

namespace cmocap {

struct ContourRun {
  ContourRun(bool closed_contour, const TrackSettings& track_settings) : closed(closed_contour), settings(track_settings) {}
  bool closed;
  TrackSettings settings;
  Points current;  // the contour at the run's current frame
  Points before;   // at the frame before it in the tracking direction, or empty
  AppearanceModel model;  // the object's (and surroundings') colours, learned where the run was (re)started
  SideColours sides;      // open contours: the colours either side, learned there too
  SnakeSystem snake;      // made once for the contour's size
  Points whole;           // closed contours: the contour when its region was last this large, moved on by the global motion since
  int whole_age = 0;      // steps since `whole` was last renewed
  Gains gain;             // how much brighter the current frame is than the one the colours were learned in
  std::vector<double> shares;  // each point's share of the contour's length where the run was (re)started
  // Closed contours: the area where the run was (re)started, changed by each step as its motion prediction
  // changed the contour's area (px^2), for the confidence's area consistency.
  double predicted_area = 0.0;
};

// Whether a step of this contour follows the frames' brightness (closed, refined by segmentation, with
// settings.follow_brightness): then it needs each frame's coarse_colour.
bool follows_brightness(bool closed, const TrackSettings& settings);

// (Re)starts the run at `points` on `frame` (a start or key frame): learns the appearance, forgets the motion.
void restart_run(ContourRun& run, SharedFrame& frame, const Points& points);

// Where another tracking of the same contour has it in the step's frame (working px), and how much that is
// to be trusted against this run's own motion prediction, in [0, 1].
struct StepGuide {
  Points points;
  double weight = 0.0;
};

// A motion prediction made outside the step (working px): a contour carried along by the one it follows.
// `support` stands in for the motion fit's support in the confidence, in [0, 1]. The step spaces the points
// along it as they were spaced at the run's (re)start: the followed contour's points slide along its outline
// unevenly, and would bunch the follower's up.
struct GivenMotion {
  Points points;
  double support = 1.0;
};

// Tracks the run's contour from `from` (its current frame) to `to` and moves the run there. `corners`: the
// run's motion_corners in `from`, when computed beforehand. With `given`, that is the motion prediction (the
// run's own is not made). With a `guide`, the motion prediction is first moved towards it by its weight
// (point by point), then refined in `to` as usual.
TrackedFrame step_run(ContourRun& run, SharedFrame& from, SharedFrame& to,
                      const std::vector<cv::Point2f>* corners = nullptr, const StepGuide* guide = nullptr,
                      const GivenMotion* given = nullptr);

}  // namespace cmocap
