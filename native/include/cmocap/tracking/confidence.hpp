#pragma once
// What a tracked contour's confidence is made of: measures of how well the contour sits on what it tracks in
// a frame, each in [0, 1], cheap enough to take at every step (a few lookups per point).

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/tiled_map.hpp"

namespace cmocap {

// Mean edge strength under the points (channel 0 of `edges`); points outside the frame count as no edge.
double edge_support(const TiledMap& edges, const Points& points);

// How clearly the closed contour `points` separates the object's colours from its surroundings' in the 8-bit
// BGR frame `bgr`, by the key's colour model `table` (log ratio outside over inside per colour): per point, the
// log ratio `offset` px outside it minus that `offset` px inside, both clipped to +-clip, averaged over the
// points and divided by 2 clip, clamped to [0, 1]. 1: clearly object-coloured just inside and surroundings-
// coloured just outside all round; 0: no colour change across the contour (it lies inside the object or in
// the background, or has taken in a part of the background). Points whose samples leave the frame are left
// out; 0 when none is left or the table is empty.
double colour_fit(const cv::Mat& bgr, const Points& points, const LogRatioTable& table, double offset = 3.0,
                  double clip = 3.0);

// How well a closed contour's enclosed `area` agrees with the area its motion predictions alone would have
// given it since its (re)start (`expected`, px^2): 1 while they agree within a factor e^tolerance, falling
// by e^-1 for each further `scale` of |log(area / expected)|; 0 for a degenerate area. A contour that took in a
// look-alike next to the object (its colours, its own motion) grows where the motion does not make it grow,
// though the colours across it fit all round.
double area_consistency(double area, double expected, double tolerance = 0.15, double scale = 0.5);

}  // namespace cmocap
