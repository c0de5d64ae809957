#pragma once
// Robust motion prediction of a contour between two frames: pyramidal Lucas-Kanade on corners near and
// inside the contour, a forward-backward check, a RANSAC-fitted global motion and a local per-part residual.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/regions.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/shared_frame.hpp"

namespace cmocap {

struct MotionEstimate {
  Points points;            // the predicted contour in the new frame
  int tracked = 0;          // corners passing the forward-backward check
  int inliers = 0;          // of those, inliers of the global motion
  cv::Mat global;           // the global motion fitted (3x3 CV_64F homography), empty when none was
};

// `points` moved by the 3x3 homography `h` (CV_64F).
Points apply_motion(const cv::Mat& h, const Points& points);

// The corners motion prediction tracks for the contour `points` (working px) in frame `from`: Shi-Tomasi
// corners (whole pixels of the frame's motion grey) inside a closed contour, near an open one, picked from the
// frame's shared corner map.
std::vector<cv::Point2f> motion_corners(SharedFrame& from, const Points& points, bool closed,
                                        const TrackSettings& settings);

// Computes the tiles of `frame`'s corner map that motion_corners reads for the contour `points` (ahead of
// that call, on a thread that would otherwise wait).
void warm_motion_corners(SharedFrame& frame, const Points& points, bool closed, const TrackSettings& settings);

// LK forward from `from` to `to` and back of each corner (motion grey px), through the frames' shared cache: a
// corner already tracked between these frames with these LK settings (by another contour) is not tracked again.
std::vector<CornerFlow> track_corners(SharedFrame& from, SharedFrame& to, const std::vector<cv::Point2f>& corners,
                                      const TrackSettings& settings, cv::Point guess = {});

// Predicts where `points` (at frame `from`, working px) are in frame `to` (the points and the global motion in
// working px, worked out on the frames' motion grey, SharedFrame::motion_grey), using (and filling) the frames'
// shared pyramids, corner map and corner flows; `corners`, when given, are motion_corners(from, points, ...)
// computed beforehand. With no usable corners the contour is returned unchanged (tracked == 0).
MotionEstimate predict_motion(SharedFrame& from, SharedFrame& to, const Points& points, bool closed,
                              const TrackSettings& settings, const std::vector<cv::Point2f>* corners = nullptr);

}  // namespace cmocap
