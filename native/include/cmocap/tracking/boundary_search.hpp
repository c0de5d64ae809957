#pragma once
// Refining a predicted closed contour onto the object boundary without a graph cut: each point searches along
// its normal for the place where the colour evidence changes from object to surroundings (and the image has
// an edge), and dynamic programming over all points keeps neighbouring offsets alike. A few ms per contour.

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/settings.hpp"

namespace cmocap {

struct BoundarySearch {
  Points points;           // the refined contour (the prediction when ok is false)
  double agreement = 0.0;  // share of points where the colours change across the found boundary, [0, 1]
  bool ok = false;         // false when the contour was degenerate or no colour model was available
};

// The outer boundary of the region the closed polyline `points` encloses (self-intersections and loops
// removed, as a filled raster would show them), with the points put back onto it in order by
// assign_in_order (`spacing_weight`, `even_spacing` as there). Returns `points` unchanged when the region
// is empty.
Points untangle_contour(const Points& points, double spacing_weight, double even_spacing);

// The colour model of the closed contour `points` in the BGR frame `bgr`, where it is known to be right (start
// or key frame): inside and the band up to settings.colour_band px around it.
ColourModel learn_boundary_colours(const cv::Mat& bgr, const Points& points, const TrackSettings& settings);

// The object's colours near each part of the closed contour `points` (LocalColours), learned with the
// whole inside's `model` (learn_boundary_colours) where the contour is known to be right.
LocalColours learn_boundary_local_colours(const cv::Mat& bgr, const Points& points, const ColourModel& model);

// `bgr` is the 8-bit colour frame in which `predicted` (closed) lies; `model` the object's colours learned
// where the contour was known (start or key frame). The model's outside colours are blended with this
// frame's (settings.background_update) before the search. `gain`: how much brighter `bgr` is than the
// model's frame, per channel (brightness.hpp); its colours are compared as they would be there. With `local` (learned
// for a contour of as many points), each point's object colours are its window's.
BoundarySearch search_boundary(const cv::Mat& bgr, const Points& predicted, const ColourModel& model,
                               const TrackSettings& settings, const Gains& gain = Gains(), const LocalColours* local = nullptr);

}  // namespace cmocap
