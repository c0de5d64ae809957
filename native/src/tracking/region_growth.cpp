#include "cmocap/tracking/region_growth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr double kOpening = 2.0;  // px: look-alike specks and hairlines are not parts
// Spreading points along a grown part never makes a step between neighbours longer than this many times the
// longest before (a part is spread over as many points as give about the usual spacing).
constexpr double kMaxStepGrowth = 3.0;

// The longest distance between neighbours of the closed contour `points`, px.
double longest_step(const Points& points) {
  double longest = 0.0;
  for (size_t i = 0; i < points.size(); ++i) longest = std::max(longest, glm::distance(points[i], points[(i + 1) % points.size()]));
  return longest;
}

// Pixels set in `mask` and not in `region` (both 0/255 CV_8U of one size), without temporaries.
double count_outside(const cv::Mat& mask, const cv::Mat& region) {
  int count = 0;
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    const uchar* r = region.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) count += (m[x] & ~r[x]) >> 7;
  }
  return count;
}

}  // namespace

Points spread_over_detours(const Points& points, Points outline, double longest_detour) {
  const int n = static_cast<int>(points.size()), m = 4 * n;
  if ((signed_area(outline) > 0.0) != (signed_area(points) > 0.0)) std::reverse(outline.begin(), outline.end());
  const Points b = resample_by_arc_length(outline, true, m);
  // The nearest sample (the lowest index among equally near ones), searched outwards from the point's x in
  // the samples sorted by x, stopping where x alone is farther than the best so far.
  std::vector<int> by_x(static_cast<size_t>(m));
  for (int j = 0; j < m; ++j) by_x[static_cast<size_t>(j)] = j;
  std::sort(by_x.begin(), by_x.end(), [&](int a, int c) { return b[static_cast<size_t>(a)].x < b[static_cast<size_t>(c)].x; });
  std::vector<int> at(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const glm::dvec2 p = points[static_cast<size_t>(i)];
    const auto start = std::lower_bound(by_x.begin(), by_x.end(), p.x, [&](int j, double x) { return b[static_cast<size_t>(j)].x < x; });
    double best = std::numeric_limits<double>::infinity();
    int arg = 0;
    const auto consider = [&](int j) {
      const glm::dvec2 d = b[static_cast<size_t>(j)] - p;
      const double d2 = glm::dot(d, d);
      if (d2 < best || (d2 == best && j < arg)) best = d2, arg = j;
    };
    for (auto k = start; k != by_x.end() && (b[static_cast<size_t>(*k)].x - p.x) * (b[static_cast<size_t>(*k)].x - p.x) <= best; ++k) consider(*k);
    for (auto k = start; k != by_x.begin() && (p.x - b[static_cast<size_t>(*(k - 1))].x) * (p.x - b[static_cast<size_t>(*(k - 1))].x) <= best; --k)
      consider(*(k - 1));
    at[static_cast<size_t>(i)] = arg;
  }
  // Samples from point 0's, step by step around the loop: a step forward longer than `longest_detour` of the
  // loop is a step back, a point that fell behind its predecessor, and joins it. Steps that add up to more
  // than one loop: the points do not follow the outline in order (it is not theirs), so they stay as they are.
  std::vector<int> t(static_cast<size_t>(n + 1), 0);
  int unwrapped = 0;
  for (int i = 1; i <= n; ++i) {
    const int step = ((at[static_cast<size_t>(i % n)] - at[static_cast<size_t>(i - 1)]) % m + m) % m;
    unwrapped += step > longest_detour * m ? step - m : step;
    t[static_cast<size_t>(i)] = std::max(unwrapped, t[static_cast<size_t>(i - 1)]);
  }
  if (unwrapped != m) return points;
  Points out = points;
  const int usual = 4;  // samples per point
  for (int i = 0; i < n; ++i) {
    if (t[static_cast<size_t>(i + 1)] - t[static_cast<size_t>(i)] <= 2 * usual) continue;
    // Widen the window [lo, hi] (point indices, hi may pass n) until its points are about evenly spaced.
    int lo = i, hi = i + 1;
    auto span = [&](int a, int c) {
      const int wraps_a = a < 0 ? -1 : 0, wraps_c = c > n ? 1 : 0;
      return t[static_cast<size_t>(c - wraps_c * n)] + wraps_c * m - (t[static_cast<size_t>(a - wraps_a * n)] + wraps_a * m);
    };
    while (hi - lo < n / 2 && span(lo, hi) > static_cast<int>(1.5 * usual * (hi - lo))) --lo, ++hi;
    const int first = t[static_cast<size_t>(((lo % n) + n) % n)] + (lo < 0 ? -m : 0);
    const double step = static_cast<double>(span(lo, hi)) / (hi - lo);
    for (int k = lo + 1; k < hi; ++k) {
      const int idx = ((k % n) + n) % n;
      const double pos = first + step * (k - lo);
      const int j = ((static_cast<int>(std::lround(pos)) + at[0]) % m + m) % m;
      out[static_cast<size_t>(idx)] = b[static_cast<size_t>(j)];
    }
  }
  return out;
}

Growth grow_region(const cv::Mat& bgr, const Points& points, const ColourModel& model, const TrackSettings& s) {
  if (model.empty()) return {points, 0.0};
  return grow_region(bgr, points, LogRatioTable(model, std::numeric_limits<float>::max()), s);
}

Growth grow_region(const cv::Mat& bgr, const Points& points, const LogRatioTable& colours, const TrackSettings& s) {
  Growth out{points, 0.0};
  if (colours.empty() || points.size() < 3 || !(s.grow_reach > 0.0)) return out;
  const Bounds b = bounding_box(points);
  const double reach = s.grow_reach * glm::length(b.hi - b.lo);
  if (!(reach >= 1.0)) return out;
  const cv::Rect box = contour_box(points, reach + 2.0, bgr.size());
  if (box.width < 4 || box.height < 4) return out;
  // Large boxes are worked on downscaled to at most settings.segment_max_pixels (nearest pixels: real
  // colours, as the colour model was learned): a part is found to a fraction of the box, at a bounded cost.
  const Workspace ws = make_workspace(bgr, box, s.segment_max_pixels, cv::INTER_NEAREST);
  const cv::Mat& image = ws.image;
  const double scale = ws.scale;
  const Points local = ws.to_local(points);
  const cv::Mat inside = contour_region_mask(local, true, 0.0, cv::Rect(0, 0, image.cols, image.rows));
  const double area = cv::countNonZero(inside);
  if (area < 16.0) return out;

  // Within the reach: the region and a round-capped band along its outline (a dilation by a disc of that
  // radius at the cost of the band's area); object-coloured pixels there, the log ratio looked up only there.
  const cv::Mat near = contour_region_mask(local, true, reach * scale, cv::Rect(0, 0, image.cols, image.rows));
  const std::vector<uchar> object_like = colours.below(static_cast<float>(-s.grow_threshold));
  const uchar* const table = object_like.data();  // locals: the byte stores below could alias members
  const int cols = inside.cols;
  cv::Mat candidate(inside.size(), CV_8U);
  for (int y = 0; y < inside.rows; ++y) {
    const uchar* n = near.ptr<uchar>(y);
    const uchar* in = inside.ptr<uchar>(y);
    const uchar* c = image.ptr<uchar>(y);
    uchar* o = candidate.ptr<uchar>(y);
    // Looked up in the band only (inside and beyond the reach come in long runs: the branches predict well).
    for (int x = 0; x < cols; ++x) o[x] = in[x] ? 255 : n[x] ? table[colours.cell(c + 3 * x)] : 0;
  }
  cv::morphologyEx(candidate, candidate, cv::MORPH_OPEN, disc_element(std::max(1.0, kOpening * scale)));
  // Too few object-like pixels outside the region to add grow_min_area: nothing grows (the common case,
  // decided before the connected components and outlines).
  if (count_outside(candidate, inside) < s.grow_min_area * area) return out;
  candidate |= inside;
  // The blob that holds the region, taken as the largest (look-alikes elsewhere in the reach are apart from
  // it and smaller; when the largest is not the region's, nothing grows): one outline pass, no labelling.
  const std::vector<cv::Point> largest = largest_outline(candidate);
  if (largest.size() < 3) return out;
  cv::Mat filled = cv::Mat::zeros(inside.size(), CV_8U);
  cv::drawContours(filled, std::vector<std::vector<cv::Point>>{largest}, 0, 255, cv::FILLED);
  const double added = count_outside(filled, inside) / area;
  if (cv::countNonZero(filled) - added * area < 0.5 * area) return out;
  if (added < s.grow_min_area) return out;

  Points outline;
  outline.reserve(largest.size());
  for (const auto& p : largest) outline.push_back(ws.to_image(p));
  if (arc_length(outline, true) <= 0.0) return out;
  const Points spread = spread_over_detours(points, outline);
  // A step much longer than any of the contour's own is a chord across the region (the points matched to the
  // wrong side of a narrow gap, e.g. along a post in front of the object): then nothing grows.
  if (longest_step(spread) > kMaxStepGrowth * longest_step(points)) return out;
  out.points = spread;
  out.grown = added;
  return out;
}

}  // namespace cmocap
