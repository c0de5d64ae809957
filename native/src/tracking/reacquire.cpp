#include "cmocap/tracking/reacquire.hpp"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr double kOpening = 2.0;   // px, as the growth's: look-alike specks and hairlines are not parts
constexpr double kMinPart = 5.0;   // parts smaller than this many grow_min_area are left (look-alike patches)
constexpr int kBridge = 3;         // px, the width of the bridge across the occluder
// Parts apart from the region need twice the growth's colour evidence (nats): under exposure flicker the key's
// colours make background inside the remembered contour look like the object (DAVIS --perturb flicker).
constexpr double kEvidence = 2.0;
// A part found again can take most of the joined outline (growth's detours are legs: up to half of it).
constexpr double kLongestDetour = 0.75;

// The closest pair of pixels of the two outlines (every second pixel of each: a bridge end within a px).
std::pair<cv::Point, cv::Point> closest_pair(const std::vector<cv::Point>& a, const std::vector<cv::Point>& b) {
  double best = std::numeric_limits<double>::infinity();
  std::pair<cv::Point, cv::Point> out{a.front(), b.front()};
  for (size_t i = 0; i < a.size(); i += 2)
    for (size_t j = 0; j < b.size(); j += 2) {
      const cv::Point d = a[i] - b[j];
      const double d2 = d.dot(d);
      if (d2 < best) best = d2, out = {a[i], b[j]};
    }
  return out;
}

}  // namespace

Growth reacquire_parts(const cv::Mat& bgr, const Points& points, const Points& whole, const LogRatioTable& colours,
                       const TrackSettings& s) {
  Growth out{points, 0.0};
  if (colours.empty() || points.size() < 3 || whole.size() < 3) return out;
  Points both = points;
  both.insert(both.end(), whole.begin(), whole.end());
  const cv::Rect box = contour_box(both, 2.0, bgr.size());
  if (box.width < 4 || box.height < 4) return out;
  const Workspace ws = make_workspace(bgr, box, s.segment_max_pixels, cv::INTER_NEAREST);
  const cv::Rect roi(0, 0, ws.image.cols, ws.image.rows);
  const cv::Mat inside = contour_region_mask(ws.to_local(points), true, 0.0, roi);
  const cv::Mat remembered = contour_region_mask(ws.to_local(whole), true, 0.0, roi);
  const double area = cv::countNonZero(inside);
  if (area < 16.0) return out;

  const std::vector<uchar> object_like = colours.below(static_cast<float>(-kEvidence * s.grow_threshold));
  cv::Mat candidate(inside.size(), CV_8U);
  for (int y = 0; y < inside.rows; ++y) {
    const uchar* in = inside.ptr<uchar>(y);
    const uchar* w = remembered.ptr<uchar>(y);
    const uchar* c = ws.image.ptr<uchar>(y);
    uchar* o = candidate.ptr<uchar>(y);
    for (int x = 0; x < inside.cols; ++x) o[x] = !in[x] && w[x] ? object_like[colours.cell(c + 3 * x)] : 0;
  }
  cv::morphologyEx(candidate, candidate, cv::MORPH_OPEN, disc_element(std::max(1.0, kOpening * ws.scale)));
  std::vector<std::vector<cv::Point>> parts;
  cv::findContours(candidate, parts, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const std::vector<cv::Point> rim = largest_outline(inside);
  if (rim.empty()) return out;
  cv::Mat joined = inside.clone();
  double added = 0.0;
  for (size_t k = 0; k < parts.size(); ++k) {
    const double part = cv::contourArea(parts[k]);
    if (part < kMinPart * s.grow_min_area * area) continue;
    const auto [from, to] = closest_pair(rim, parts[k]);
    cv::drawContours(joined, parts, static_cast<int>(k), 255, cv::FILLED);
    cv::line(joined, from, to, 255, std::max(1, static_cast<int>(kBridge * ws.scale + 0.5)));
    added += part;
  }
  if (added <= 0.0) return out;
  const std::vector<cv::Point> outline_px = largest_outline(joined);
  if (outline_px.size() < 3) return out;
  Points outline;
  outline.reserve(outline_px.size());
  for (const auto& p : outline_px) outline.push_back(ws.to_image(p));
  if (arc_length(outline, true) <= 0.0) return out;
  out.points = spread_over_detours(points, outline, kLongestDetour);
  out.grown = added / area;
  return out;
}

}  // namespace cmocap
