#pragma once
// Refining a predicted closed contour onto the object boundary by appearance: by default the boundary search
// along the normals (boundary_search.hpp); with settings.graph_cut, GrabCut (colour models of inside and
// outside with a graph cut) in a band around the prediction, the points then put onto the segmented boundary
// in order.

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/settings.hpp"

namespace cmocap {

struct Refinement {
  Points points;           // the refined contour (the prediction when ok is false)
  // [0, 1]: the boundary search's share of points where the colours change across the found boundary;
  // GrabCut's intersection over union of the predicted and the segmented region.
  double agreement = 0.0;
  bool ok = false;         // false when the region was too small or the segmentation found nothing
};

// The colour model of a contour's inside (GrabCut's 5-component Gaussian mixture), learned where the contour is
// known to be right (the start frame, a key frame) and kept: the object's colours change less than the
// background's, whose model is learned afresh in each frame.
// With settings.graph_cut off, the colour histograms of the boundary search instead (see boundary_search.hpp).
struct AppearanceModel {
  cv::Mat foreground;  // GrabCut model (1 x 65 CV_64F); empty when it could not be learned
  ColourModel colours; // boundary search model
  LogRatioTable object_ratio;  // its log ratios, unclipped (region growth), made once per key
  LocalColours local;          // boundary search with settings.local_colours: the object's colours near each part
};

// Learns the inside colours of the closed contour `points` in the 8-bit BGR frame `bgr`. With `earlier` (the
// boundary search's colours learned at an earlier key of the same tracking, binned alike), the object's
// colours are the mean of those and the ones learned here: a key drawn across something in front (a post, to
// keep the animal one contour) then does not teach the post as the animal.
AppearanceModel learn_appearance(const cv::Mat& bgr, const Points& points, const TrackSettings& settings,
                                 const AppearanceModel* earlier = nullptr);

// `bgr` is the 8-bit colour frame in which `predicted` (closed) lies; with an empty model the inside
// colours are learned from the prediction itself (GrabCut) or the prediction is kept (boundary search).
// `gain`: how much brighter `bgr` is than the model's frame per channel (brightness.hpp), undone before colours
// compare.
Refinement refine_by_segmentation(const cv::Mat& bgr, const Points& predicted, const AppearanceModel& model,
                                  const TrackSettings& settings, const Gains& gain = Gains());

}  // namespace cmocap
