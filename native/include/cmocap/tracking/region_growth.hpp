#pragma once
// Completing a closed contour that left out part of its object (a leg the tracking lost before a key, so
// the key snapped onto the body): the region it encloses grows into neighbouring pixels whose colour is
// much more the object's than the surroundings' (ColourModel), up to a reach beyond the outline, and the
// points are put in order onto the grown region's outline.

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/settings.hpp"

namespace cmocap {

struct Growth {
  Points points;        // the contour on the grown outline (the input when nothing grew)
  double grown = 0.0;   // area added, as a fraction of the enclosed area
};

// `points` (closed) in the 8-bit BGR frame `bgr`; `model` learned from them there. Pixels within
// settings.grow_reach (fraction of the contour's bounding-box diagonal) of the region whose log ratio
// (outside_log_ratio) is below -settings.grow_threshold, connected to the region, are added (after an
// opening of 2 px that drops hairline and single-pixel look-alikes; look-alikes apart from the region are
// left out, and when one is larger than the grown region nothing grows). When that adds less than
// settings.grow_min_area of the area, the points are returned as they are; otherwise the points next to
// each grown part spread along it in order (as few neighbours as give about the contour's usual spacing
// there), and the others stay where they are. Boxes over settings.segment_max_pixels are grown downscaled
// (nearest pixels), so that the cost per frame stays bounded at any contour size.
Growth grow_region(const cv::Mat& bgr, const Points& points, const ColourModel& model, const TrackSettings& settings);
// The same with the model's unclipped log-ratio table made beforehand (once per key, not per frame).
Growth grow_region(const cv::Mat& bgr, const Points& points, const LogRatioTable& object_ratio, const TrackSettings& settings);

// The closed contour `points` put onto `outline` (closed, the outline of a region grown from theirs): each
// point's place on it (nearest of 4 samples per point, kept in order), then the points around every stretch
// the points skip (a grown part: the outline's arc between two neighbours much longer than the usual
// spacing) spread evenly along it, taking in as few neighbours either side as give about the usual spacing
// there; the other points stay where they are. `points` unchanged when they do not follow it in order. A
// detour can take up to `longest_detour` of the outline (a share in (0, 1)); beyond that it reads as points
// out of order.
Points spread_over_detours(const Points& points, Points outline, double longest_detour = 0.5);

}  // namespace cmocap
