#include "cmocap/tracking/region_growth.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/assign.hpp"
#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr double kOpening = 2.0;  // px: look-alike specks and hairlines are not parts
constexpr double kKeep = 1.0;     // px: points this close to the new outline stay where they are

}  // namespace

Growth grow_region(const cv::Mat& bgr, const Points& points, const ColourModel& model, const TrackSettings& s) {
  Growth out{points, 0.0};
  if (model.empty() || points.size() < 3 || !(s.grow_reach > 0.0)) return out;
  glm::dvec2 lo = points[0], hi = points[0];
  for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double reach = s.grow_reach * glm::length(hi - lo);
  if (!(reach >= 1.0)) return out;
  const cv::Rect box = contour_box(points, reach + 2.0, bgr.size());
  if (box.width < 4 || box.height < 4) return out;
  const cv::Mat inside = contour_region_mask(points, true, 0.0, box);
  const double area = cv::countNonZero(inside);
  if (area < 16.0) return out;

  cv::Mat near, candidate;
  cv::dilate(inside, near, disc_element(reach));
  candidate = (outside_log_ratio(model, bgr(box)) < static_cast<float>(-s.grow_threshold)) & near;
  cv::morphologyEx(candidate | inside, candidate, cv::MORPH_OPEN, disc_element(kOpening));
  candidate |= inside;
  // Only what is connected to the region: look-alikes elsewhere in the reach are not the object.
  cv::Mat labels;
  cv::connectedComponents(candidate, labels, 8, CV_32S);
  std::vector<char> touches(static_cast<size_t>(box.area()) + 1, 0);
  for (int y = 0; y < inside.rows; ++y)
    for (int x = 0; x < inside.cols; ++x)
      if (inside.at<uchar>(y, x)) touches[static_cast<size_t>(labels.at<int>(y, x))] = 1;
  cv::Mat grown = cv::Mat::zeros(inside.size(), CV_8U);
  for (int y = 0; y < grown.rows; ++y)
    for (int x = 0; x < grown.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0 && touches[static_cast<size_t>(l)]) grown.at<uchar>(y, x) = 255;
    }
  std::vector<std::vector<cv::Point>> blobs;
  cv::findContours(grown, blobs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto largest = std::max_element(blobs.begin(), blobs.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  if (largest == blobs.end() || largest->size() < 3) return out;
  cv::Mat filled = cv::Mat::zeros(inside.size(), CV_8U);
  cv::drawContours(filled, blobs, static_cast<int>(largest - blobs.begin()), 255, cv::FILLED);
  const double added = cv::countNonZero(filled & ~inside) / area;
  if (added < s.grow_min_area) return out;

  Points outline;
  outline.reserve(largest->size());
  for (const auto& p : *largest) outline.emplace_back(p.x + box.x, p.y + box.y);
  if (arc_length(outline, true) <= 0.0) return out;
  const Points placed = assign_in_order(points, outline, s.spacing_weight, s.even_spacing);
  // Keep the points that are on the new outline already (whole-pixel outline, sub-pixel points).
  cv::Mat off = cv::Mat::ones(inside.size(), CV_8U);
  cv::drawContours(off, blobs, static_cast<int>(largest - blobs.begin()), 0, 1);
  cv::Mat distance;
  cv::distanceTransform(off, distance, cv::DIST_L2, 3);
  for (size_t i = 0; i < points.size(); ++i) {
    const long x = std::lround(points[i].x) - box.x, y = std::lround(points[i].y) - box.y;
    const bool on = x >= 0 && y >= 0 && x < distance.cols && y < distance.rows &&
                    distance.at<float>(static_cast<int>(y), static_cast<int>(x)) <= kKeep;
    out.points[i] = on && glm::distance(placed[i], points[i]) <= 2.0 * kKeep ? points[i] : placed[i];
  }
  out.grown = added;
  return out;
}

}  // namespace cmocap
