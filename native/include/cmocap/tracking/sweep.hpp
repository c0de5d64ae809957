#pragma once
// A sweep through a clip in one direction that tracks several contours ("legs") together, one frame at a
// time: each frame's shared work (grey frame, pyramids, edge and corner maps) is done once for all of them,
// then the contours' steps run in parallel (cv::parallel_for_, as many threads as cv::getNumThreads()).
// While the contours step, the next frame is loaded (and its pyramids built) as one more task, and each
// contour picks its corners for the next step where it arrived: with two threads the frame-level work then
// runs beside the contours' steps instead of before them. With fewer contours stepping than threads, that
// task also fills tiles of the edge and corner maps the contours will read in the frame they step into
// (where their points will be if they move as in their last step): the values are the same whoever
// computes them, and a lone outline's step then finds most of them made.
// Each contour's result is exactly what it would be tracked alone, except a follower's (Leg::follow): it is
// stepped after the others, carried along by the contour it follows. Contours are tracked on frames at their
// working scale (settings.working_size): the frame work is shared by the contours of one scale, and their
// points are converted to and from the clip's pixels here.

#include <map>
#include <optional>
#include <vector>

#include "cmocap/tracking/contour_step.hpp"

namespace cmocap {

// One contour's part of a sweep: tracked from frame `first` to `last` (in the sweep's direction),
// restarted from its anchors (first is one) wherever it passes them, and guided where it has guides
// (points in clip pixels; StepGuide, contour_step.hpp). A leg that follows another (`follow`, its index in
// the sweep's legs; that one must not follow a third) takes that one's motion (carried_along) as its motion
// prediction in every step both make, then is refined on its own: a piece of an outline rides on the whole
// outline, whose colour models hold it where the piece's own motion fit would slip. A leg may instead be
// carried by the frames of a contour tracked before (`carrier`).
struct Leg {
  int first = 0, last = 0;
  std::map<int, Points> anchors;
  bool closed = true;
  TrackSettings settings;
  std::map<int, StepGuide> guides;
  int follow = -1;
  // Or, tracked before this sweep, the frames (clip px) of the contour this leg follows: it is carried along
  // by them in every step whose two frames they hold.
  std::map<int, TrackedFrame> carrier;
};

class Sweep {
 public:
  // direction +1 or -1; the sweep runs from the earliest `first` to the latest `last`. Legs are validated by
  // the caller (frames in the clip, first in anchors, first..last in the direction).
  Sweep(FrameProvider& frames, int direction, std::vector<Leg> legs);

  int frame() const { return frame_; }  // the frame reached so far
  bool done() const { return frame_ == end_; }
  // Moves every leg that runs through the next frame into it. Returns one result per leg (std::nullopt for
  // the legs not in that frame): tracked, or the anchor itself (confidence 1) at an anchor.
  std::vector<std::optional<TrackedFrame>> advance();
  // Restarts leg `i` (which must be in the current frame) from `points` at the current frame.
  void restart(size_t i, const Points& points);
  // Leg i's contour where it is, clip pixels: as given where it restarted (a key, a correction: unrounded, and
  // without what the restart grew) until it steps on.
  Points points(size_t i) const;
  bool in_frame(size_t i) const;  // leg i is at the current frame

 private:
  bool covers(const Leg& leg, int frame) const;  // first <= frame <= last in the direction
  // Leg i is carried along in the step into `to`, by the leg it follows (both tracked from the frame before)
  // or by its carrier (holding both frames); not at its own anchors.
  bool carried(size_t i, int to) const;
  // Orders legs by the box of their current points (working px: a step's cost, roughly), largest first.
  void largest_first(std::vector<size_t>& legs) const;
  SharedFrames& frames_of(size_t i) { return shared_.at(scale_[i]); }
  // The frame-level work of one scale's stepping legs from frame a to b: pyramids, corners (those not
  // picked in a at the end of the step before), LK batches.
  void prepare_motion(SharedFrame& a, SharedFrame& b, const std::vector<size_t>& stepped);
  // Leg i picks corners in `frame` (after stepping into it) for a step of its own beyond it.
  bool picks_corners_in(size_t i, int frame) const;
  // Leg i's corners for its next step, picked in `frame` (where its contour now is), if it goes on.
  void pick_next_corners(size_t i, SharedFrame& frame);
  // Loads the frame after `to` (and its pyramids) into each scale's spare slot, if a leg goes on to it.
  void load_ahead(int to, int keep);
  // Restarts leg i's run in `frame` from `points` (clip px), which points(i) gives back as they are until
  // the run steps on (converting them to working px and back would round them).
  void restart_from(size_t i, SharedFrame& frame, const Points& points);
  Points tracked_points(size_t i) const;  // leg i's run where it is (what it steps on from), clip pixels

  int dir_, frame_, end_;
  cv::Size clip_size_;
  std::vector<Leg> legs_;
  std::vector<ContourRun> runs_;
  std::vector<WorkingScale> scale_;  // per leg
  std::vector<Points> given_;        // per leg: the clip px points it last restarted from
  std::map<WorkingScale, SharedFrames> shared_;
  // Per leg: its motion corners and the frame they were picked in (-1: none; restarts forget them).
  std::vector<std::vector<cv::Point2f>> corners_;
  std::vector<int> corners_frame_;
};

}  // namespace cmocap
