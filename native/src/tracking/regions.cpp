#include "cmocap/tracking/regions.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cmocap {

cv::Rect contour_box(const Points& points, double margin, cv::Size size) {
  const Bounds b = bounding_box(points);
  const double x0 = b.lo.x, x1 = b.hi.x, y0 = b.lo.y, y1 = b.hi.y;
  // Clamp before converting so that far-away points cannot overflow int.
  auto clamp = [](double v, int hi) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(hi) + 1.0)); };
  const cv::Rect box(cv::Point(clamp(std::floor(x0 - margin), size.width), clamp(std::floor(y0 - margin), size.height)),
                     cv::Point(clamp(std::ceil(x1 + margin) + 1, size.width), clamp(std::ceil(y1 + margin) + 1, size.height)));
  return box & cv::Rect(cv::Point(0, 0), size);
}

std::vector<cv::Point> integer_polyline(const Points& points, cv::Point offset) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const double x = std::clamp(p.x, -1e6, 1e6), y = std::clamp(p.y, -1e6, 1e6);
    out.emplace_back(static_cast<int>(std::lround(x)) - offset.x, static_cast<int>(std::lround(y)) - offset.y);
  }
  return out;
}

cv::Mat contour_region_mask(const Points& points, bool closed, double band, cv::Rect roi) {
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
  const std::vector<std::vector<cv::Point>> poly{integer_polyline(points, roi.tl())};
  if (closed) cv::fillPoly(mask, poly, 255);
  const int thickness = std::max(1, static_cast<int>(std::lround(2.0 * band)));
  cv::polylines(mask, poly, closed, 255, thickness);
  return mask;
}

Points Workspace::to_local(const Points& points) const {
  Points out(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    out[i] = {(points[i].x - origin.x + 0.5) * scale - 0.5, (points[i].y - origin.y + 0.5) * scale - 0.5};
  return out;
}

Workspace make_workspace(const cv::Mat& bgr, cv::Rect box, double max_pixels, int interpolation) {
  Workspace ws{bgr(box), cv::Point2d(box.x, box.y), 1.0};
  if (max_pixels > 0.0 && box.area() > max_pixels) {
    ws.scale = std::sqrt(max_pixels / box.area());
    cv::resize(bgr(box), ws.image, cv::Size(), ws.scale, ws.scale, interpolation);
    ws.scale = static_cast<double>(ws.image.cols) / box.width;
  }
  return ws;
}

std::vector<cv::Point> largest_outline(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto largest = std::max_element(outlines.begin(), outlines.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  return largest == outlines.end() ? std::vector<cv::Point>{} : *largest;
}

cv::Mat disc_element(double radius) {
  const int r = std::max(1, static_cast<int>(std::lround(radius)));
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

}  // namespace cmocap
