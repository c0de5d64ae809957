#pragma once
// Per-point motion of a closed contour from dense optical flow (OpenCV's DIS) inside it: each point moves by
// the median flow of the object pixels next to it, so a leg swinging away from the body carries its own
// points, which corner tracking with a global fit and smooth residual cannot (too few corners on a thin part).

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/settings.hpp"

namespace cmocap {

// `points` (closed) in the greyscale frame `from`; returns where each point is in `to` (same size as
// `from`): the median of the flow over the contour's inside (1 px in from its outline) within
// settings.dense_flow_radius px of the point. Points with fewer than 3 such pixels (off the frame, a
// hairline part) get `fallback`'s position. The flow is computed on the contour's box, downscaled to at
// most settings.segment_max_pixels.
Points dense_flow_motion(const cv::Mat& from, const cv::Mat& to, const cv::Mat& from_bgr, const ColourModel& colours,
                         const Points& points, const Points& fallback, const TrackSettings& settings);

}  // namespace cmocap
