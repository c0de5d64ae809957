#pragma once
// Finding parts of an object again after an occluder split it: a post or a passer-by in front of the animal
// cuts its region in two, the refinement keeps one side, and the other side (and what re-emerges behind the
// occluder) would be lost for good. The contour as it last looked whole, moved on with the object, says where
// those parts are.

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/region_growth.hpp"
#include "cmocap/tracking/settings.hpp"

namespace cmocap {

// `points` (closed) in the 8-bit BGR frame `bgr`; `whole` (closed) the contour when its region was last as large,
// moved on with the object. Pixels inside `whole` and outside `points` whose colour is very clearly the object's
// (`object_ratio` below -2 x settings.grow_threshold, after the growth's 2 px opening) form parts; each part of at
// least 5 x settings.grow_min_area of the region's area is joined to the region by a 3 px bridge between their
// nearest outline pixels (across the occluder), and the points spread over the joined outline as in
// grow_region. `grown` is the area added as a fraction of the region's; the points come back unchanged when
// no part is large enough. Boxes over settings.segment_max_pixels are worked on downscaled.
Growth reacquire_parts(const cv::Mat& bgr, const Points& points, const Points& whole, const LogRatioTable& object_ratio,
                       const TrackSettings& settings);

}  // namespace cmocap
