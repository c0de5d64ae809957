#pragma once
// Image regions around a contour: the box the tracker works in and the pixel masks it samples.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// Bounding box of the points grown by `margin` px, clipped to an image of `size` (may be empty).
cv::Rect contour_box(const Points& points, double margin, cv::Size size);

// The points rounded to pixels, relative to `offset`.
std::vector<cv::Point> integer_polyline(const Points& points, cv::Point offset);

// CV_8U mask (255 inside) of the box `roi`: the inside of a closed contour plus everything within `band` px
// of the polyline (open contours: the band only).
cv::Mat contour_region_mask(const Points& points, bool closed, double band, cv::Rect roi);

// Elliptic structuring element of radius `radius` px (rounded, at least 1) for erosion and dilation.
cv::Mat disc_element(double radius);

}  // namespace cmocap
