#pragma once
// Tracking a contour through a clip: per step, a robust motion prediction, appearance refinement onto the
// object boundary (closed contours) and the snake, with a confidence the user interface can flag.

#include <exception>
#include <functional>
#include <map>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/contours/subdivide.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/working_scale.hpp"

namespace cmocap {

struct TrackedFrame {
  int frame = 0;
  Points points;
  // How likely the contour is on its feature, [0, 1]: support of the motion fit (corners tracked and
  // inliers), agreement of prediction and segmentation, edge strength under the points and (closed
  // contours) the key's colours across it (docs/api.md, "Confidence").
  double confidence = 0.0;
  // Per point: outside the image (x or y beyond the pixel centres' range +-0.5). A tracked point that left
  // the image is returned on the image's border (its nearest pixel centre), where the visible outline meets
  // the frame's edge; the tracking itself goes on from where the motion took it, so that the part comes
  // back when it re-enters. Given points (starts, keys) are returned as given.
  std::vector<bool> outside;
};

// Told after each frame of a long tracking call how many contour-frames are done of how many; returns
// whether to go on.
using TrackProgress = std::function<bool(long done, long total)>;

// One step from frame `from` to frame `to` (any two frames, usually neighbours). `before` is the contour at
// the frame before `from` in the tracking direction, or empty; it gives a constant-velocity guess used when
// motion prediction is off or finds nothing to track. Throws OutOfRange for frames outside the clip and
// InvalidArgument for bad contours.
TrackedFrame track_step(FrameProvider& frames, int from, int to, const Points& at_from, const Points& before,
                        bool closed, const TrackSettings& settings);

// The contour at every frame from `start` to `end` inclusive (end may be before start: backward), given the
// contour at `start` and optional user key contours at frames inside the range. At a key the key is returned
// (confidence 1); between two keys the contour is tracked back from the later key, then forward from the
// earlier one with each step's prediction drawn towards the contour tracked back by closeness in time to the
// later key (StepGuide) before it is refined.
// `progress`, when given, is called after every frame with the frames tracked so far and in all (with keys
// the contour is tracked through the frames between them twice, so the total counts them twice); when it
// returns false tracking stops there and the result holds the frames already final: the start frame, then
// as many frames in tracking order as were reached (a prefix of the full result; only the start frame when
// it stopped while tracking back from a key). A frame that cannot be read while tracking (OutOfRange: past a
// clip's last decodable frame; IoError: an unreadable image) is thrown, or, with `unread`, stops the tracking
// there as progress would, the error kept in *unread: what was tracked is not lost.
std::vector<TrackedFrame> track_range(FrameProvider& frames, int start, int end, const Points& at_start,
                                      const std::map<int, Points>& keys, bool closed, const TrackSettings& settings,
                                      const TrackProgress& progress = {}, std::exception_ptr* unread = nullptr);

// The flags of TrackedFrame::outside for an image of `size`.
std::vector<bool> outside_image(const Points& points, cv::Size size);

// `tracked` as its caller gets it from an image of `size`: the points flagged outside moved onto the image's
// nearest pixel centre (flags unchanged).
TrackedFrame on_image(TrackedFrame tracked, cv::Size size);

// A result tracked at the working scale, in the pixels of a clip of size `clip` (points and outside flags).
TrackedFrame in_clip(const WorkingScale& scale, TrackedFrame working, cv::Size clip);

// How a contour given as `versions` (clip px: its start and keys) is subdivided for tracking with `settings` on
// a clip of size `clip`: settings.max_spacing is in working px.
Subdivision tracking_subdivision(const std::vector<const Points*>& versions, bool closed, const TrackSettings& settings,
                                 cv::Size clip);

// A frame tracked with the contour subdivided by `sub`, with only the contour's own points (and flags).
TrackedFrame given_points(const Subdivision& sub, TrackedFrame tracked);

}  // namespace cmocap
