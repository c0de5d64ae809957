#pragma once
// Tracking several contours of one clip together: each frame's shared work (grey frame, pyramids, edge and
// corner maps) is done once for all of them and their steps run in parallel (cv::getNumThreads() threads).
// Every contour keeps its own settings and gets exactly the result it would get tracked alone, unless it
// follows another (`follow`): then its motion prediction is the motion of that one (Leg::follow, sweep.hpp).

#include <map>
#include <memory>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/tracker.hpp"

namespace cmocap {

class Sweep;

// Interactive tracking: all contours from frame `start` towards `end`, one frame per advance(), so that the
// user interface can show each frame's result as it comes, stop between frames (just stop calling), and
// correct a contour (set_points) before going on.
class FrameTracker {
 public:
  struct Contour {
    Points points;  // at the start frame
    bool closed = true;
    TrackSettings settings;
    int follow = -1;  // the index of the contour this one follows, or -1
  };
  // Throws OutOfRange for frames outside the clip, InvalidArgument for no or bad contours.
  FrameTracker(FrameProvider& frames, int start, int end, std::vector<Contour> contours);
  ~FrameTracker();
  FrameTracker(const FrameTracker&) = delete;
  FrameTracker& operator=(const FrameTracker&) = delete;

  int start() const { return start_; }
  int end() const { return end_; }
  int frame() const;   // the frame the contours are at: start, then each frame advanced to
  bool done() const;   // frame() == end()
  size_t size() const { return count_; }
  // Tracks every contour into the next frame; their results there, in order. Throws OutOfRange when done.
  std::vector<TrackedFrame> advance();
  // Replaces contour i at the current frame (a user's correction, or a key): tracking goes on from it. Drawn
  // the other way round from where the contour is, it is numbered backwards first (directed_like).
  void set_points(size_t i, const Points& points);
  // Contour i where tracking goes on from: as advance() returned it, except that points which left the image
  // are where the motion took them, not on its border (TrackedFrame::outside).
  Points points(size_t i) const;

 private:
  int start_, end_;
  size_t count_;
  cv::Size frame_size_;
  std::vector<Subdivision> subdivisions_;  // each contour's, for its tracking (tracking_subdivision)
  std::vector<bool> closed_;               // each contour's
  std::unique_ptr<Sweep> sweep_;
};

// A contour for track_contours: as the arguments of track_range.
struct ContourTrack {
  int start = 0, end = 0;
  Points points;               // at start
  std::map<int, Points> keys;  // user key contours inside the range
  bool closed = true;
  TrackSettings settings;
  // The index of the contour this one follows, or -1. It is carried along by that one's motion in every
  // frame both track: in the sweeps they share, or, when it could not be (other directions, or keys on this
  // one only), after the other contours, by that one's final frames. Elsewhere it is tracked on its own. The
  // followed contour must not follow another.
  int follow = -1;
};

// track_range for several contours at once (each may have its own range, keys and settings), sharing
// per-frame work: result k equals track_range of contour k alone, unless it follows another. Throws as
// track_range, and InvalidArgument for a bad `follow`, before any work; `progress` and `unread` as
// track_range's (`done` counts every contour's frames; a frame not read stops every contour there).
std::vector<std::vector<TrackedFrame>> track_contours(FrameProvider& frames, const std::vector<ContourTrack>& contours,
                                                      const TrackProgress& progress = {},
                                                      std::exception_ptr* unread = nullptr);

}  // namespace cmocap
