#include "cmocap/contours/contour.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "cmocap/core/errors.hpp"

namespace cmocap {

int min_points(bool closed) { return closed ? 3 : 2; }

void validate_contour(const Points& points, bool closed, const char* what) {
  if (static_cast<int>(points.size()) < min_points(closed))
    throw InvalidArgument(std::string(what) + ": " + (closed ? "a closed" : "an open") + " contour needs at least " +
                          std::to_string(min_points(closed)) + " points, got " + std::to_string(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      throw InvalidArgument(std::string(what) + ": point " + std::to_string(i) + " is not finite");
}

std::vector<double> cumulative_arc_length(const Points& points, bool closed) {
  std::vector<double> s(points.size() + (closed ? 1 : 0), 0.0);
  for (size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + glm::distance(points[i - 1], points[i % points.size()]);
  return s;
}

double arc_length(const Points& points, bool closed) {
  return points.empty() ? 0.0 : cumulative_arc_length(points, closed).back();
}

namespace {

// The points at arc lengths `at` (increasing, within 0 .. the length) along the polyline with cumulative
// lengths `s`.
Points at_lengths(const Points& points, const std::vector<double>& s, const std::vector<double>& at) {
  Points out(at.size());
  size_t seg = 0;
  for (size_t k = 0; k < at.size(); ++k) {
    const double t = at[k];
    while (seg + 2 < s.size() && s[seg + 1] < t) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double u = len > 0.0 ? (t - s[seg]) / len : 0.0;
    out[k] = glm::mix(points[seg], points[(seg + 1) % points.size()], u);
  }
  return out;
}

}  // namespace

Points resample_by_arc_length(const Points& points, bool closed, int count) {
  validate_contour(points, closed);
  if (count < min_points(closed))
    throw InvalidArgument("resample: need at least " + std::to_string(min_points(closed)) + " points, got " +
                          std::to_string(count));
  const std::vector<double> s = cumulative_arc_length(points, closed);
  const double total = s.back();
  if (total <= 0.0) return Points(static_cast<size_t>(count), points.front());
  const double step = total / (closed ? count : count - 1);
  std::vector<double> at(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) at[static_cast<size_t>(k)] = std::min(step * k, total);
  return at_lengths(points, s, at);
}

Points resample_at(const Points& points, bool closed, const std::vector<double>& shares) {
  validate_contour(points, closed);
  const std::vector<double> s = cumulative_arc_length(points, closed);
  const double total = s.back();
  if (total <= 0.0) return Points(shares.size(), points.front());
  std::vector<double> at;
  for (double share : shares) at.push_back(std::clamp(share, 0.0, 1.0) * total);
  return at_lengths(points, s, at);
}

std::vector<double> arc_shares(const Points& points, bool closed) {
  if (points.empty()) return {};
  std::vector<double> s = cumulative_arc_length(points, closed);
  const double total = s.back();
  s.resize(points.size());
  for (double& v : s) v = total > 0.0 ? v / total : 0.0;
  return s;
}

Points normals(const Points& points, bool closed) {
  const size_t n = points.size();
  Points out(n, glm::dvec2(0.0));
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 prev = (i > 0) ? points[i - 1] : (closed ? points[n - 1] : points[i]);
    const glm::dvec2 next = (i + 1 < n) ? points[i + 1] : (closed ? points[0] : points[i]);
    const glm::dvec2 t = next - prev;
    const double len = glm::length(t);
    if (len > 0.0) out[i] = glm::dvec2(-t.y, t.x) / len;
  }
  return out;
}

namespace {

// Whether segments (a, b) and (c, d) cross (touching counts).
bool segments_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  // The boxes first: most pairs of a contour's edges are far apart.
  if (std::min(a.x, b.x) > std::max(c.x, d.x) || std::min(c.x, d.x) > std::max(a.x, b.x) ||
      std::min(a.y, b.y) > std::max(c.y, d.y) || std::min(c.y, d.y) > std::max(a.y, b.y))
    return false;
  auto side = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0);
}

}  // namespace

// A closed polygon is simple when no two non-adjacent edges cross. Edges in order of their leftmost x, each
// tested only against the earlier ones whose x range reaches it (a sweep: about n log n, not n^2 / 2 tests).
bool is_simple(const Points& p) {
  const size_t n = p.size();
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  const auto left = [&](size_t i) { return std::min(p[i].x, p[(i + 1) % n].x); };
  const auto right = [&](size_t i) { return std::max(p[i].x, p[(i + 1) % n].x); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return left(a) < left(b); });
  std::vector<size_t> active;
  for (const size_t i : order) {
    const double x = left(i);
    active.erase(std::remove_if(active.begin(), active.end(), [&](size_t j) { return right(j) < x; }), active.end());
    for (const size_t j : active) {
      const size_t gap = i > j ? i - j : j - i;
      if (gap == 1 || gap == n - 1) continue;  // neighbours (through the closing edge too) share a point
      if (segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
    active.push_back(i);
  }
  return true;
}

double signed_area(const Points& points) {
  double a = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::dvec2& p = points[i];
    const glm::dvec2& q = points[(i + 1) % points.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

Bounds bounding_box(const Points& points) {
  if (points.empty()) return {};
  Bounds b{points[0], points[0]};
  for (const auto& p : points) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
  return b;
}

}  // namespace cmocap
