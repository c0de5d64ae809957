#include "cmocap/contours/propagate.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "cmocap/core/errors.hpp"

namespace cmocap {

namespace {
Points blend(const Points& at_a, int frame_a, const Points& at_b, int frame_b, int target) {
  if (at_a.size() != at_b.size())
    throw InvalidArgument("contours at frames " + std::to_string(frame_a) + " and " + std::to_string(frame_b) +
                          " have different sizes (" + std::to_string(at_a.size()) + " and " +
                          std::to_string(at_b.size()) + " points)");
  if (frame_a == frame_b) throw InvalidArgument("need two different frames, got " + std::to_string(frame_a) + " twice");
  const double u = static_cast<double>(target - frame_a) / static_cast<double>(frame_b - frame_a);
  Points out(at_a.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = at_a[i] + u * (at_b[i] - at_a[i]);
  return out;
}
}  // namespace

Points extrapolate_contour(const Points& at_a, int frame_a, const Points& at_b, int frame_b, int target) {
  return blend(at_a, frame_a, at_b, frame_b, target);
}

Points interpolate_contour(const Points& at_a, int frame_a, const Points& at_b, int frame_b, int target) {
  const bool inside = (target - frame_a) * (target - frame_b) <= 0;
  if (!inside)
    throw InvalidArgument("frame " + std::to_string(target) + " is not between key frames " +
                          std::to_string(frame_a) + " and " + std::to_string(frame_b));
  return blend(at_a, frame_a, at_b, frame_b, target);
}

Points carried_along(const Points& from, const Points& to, const Points& points) {
  if (from.empty() || from.size() != to.size())
    throw InvalidArgument("carried along: the contour has " + std::to_string(from.size()) + " points at one frame and " +
                          std::to_string(to.size()) + " at the other");
  std::vector<double> gaps;
  for (size_t i = 0; i + 1 < from.size(); ++i) gaps.push_back(glm::length(from[i + 1] - from[i]));
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
  const double spacing = gaps.empty() ? 0.0 : gaps[gaps.size() / 2];
  Points out(points.size());
  std::vector<double> d2(from.size());
  for (size_t k = 0; k < points.size(); ++k) {
    for (size_t i = 0; i < from.size(); ++i) {
      const glm::dvec2 d = points[k] - from[i];
      d2[i] = glm::dot(d, d);
    }
    const double nearest = *std::min_element(d2.begin(), d2.end());
    const double width = 0.5 * std::max(spacing, std::sqrt(nearest));
    // Weights relative to the nearest point's, so that a point far from the contour is not left with none.
    const double inv = width > 0.0 ? 1.0 / (2.0 * width * width) : 0.0;
    glm::dvec2 moved(0.0);
    double total = 0.0;
    for (size_t i = 0; i < from.size(); ++i) {
      const double w = inv > 0.0 ? std::exp(-(d2[i] - nearest) * inv) : (d2[i] == nearest ? 1.0 : 0.0);
      moved += w * (to[i] - from[i]);
      total += w;
    }
    out[k] = points[k] + moved / total;
  }
  return out;
}

}  // namespace cmocap
