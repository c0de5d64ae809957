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

// A box of a frame, downscaled when it has more than `max_pixels` (0: never), with the mapping of pixel
// centres between frame and box pixels both ways: bounds the cost of per-pixel work on large regions.
struct Workspace {
  cv::Mat image;
  cv::Point2d origin;
  double scale = 1.0;  // box px per frame px
  Points to_local(const Points& points) const;
  glm::dvec2 to_image(cv::Point p) const {
    return {(p.x + 0.5) / scale - 0.5 + origin.x, (p.y + 0.5) / scale - 0.5 + origin.y};
  }
};
// `interpolation`: cv::INTER_AREA (averaged colours) or cv::INTER_NEAREST (real colours, for colour models).
Workspace make_workspace(const cv::Mat& bgr, cv::Rect box, double max_pixels, int interpolation);

// The outer outline of the largest blob (by enclosed area) of the 0/255 CV_8U `mask`, in its pixels; empty
// when the mask is empty.
std::vector<cv::Point> largest_outline(const cv::Mat& mask);

// Elliptic structuring element of radius `radius` px (rounded, at least 1) for erosion and dilation.
cv::Mat disc_element(double radius);

}  // namespace cmocap
