#include "cmocap/tracking/key_direction.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "cmocap/tracking/assign.hpp"

namespace cmocap {

namespace {

// An open key runs the other way when its ends lie nearer reference's other ends than this share of the
// distances to the same ends (a leg turning by up to about 140 degrees between two keys does not).
constexpr double kClearlyCrossed = 0.5;

glm::dvec2 centroid(const Points& points) {
  glm::dvec2 sum(0.0);
  for (const auto& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

// `points` moved to their centroid and scaled to an RMS radius of 1 (when they do not all coincide).
Points normalised(const Points& points) {
  const glm::dvec2 centre = centroid(points);
  double spread = 0.0;
  for (const auto& p : points) spread += glm::dot(p - centre, p - centre);
  spread = std::sqrt(spread / static_cast<double>(points.size()));
  Points out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = spread > 0.0 ? (points[i] - centre) / spread : points[i] - centre;
  return out;
}

bool runs_the_other_way(const Points& key, const Points& reference, bool closed) {
  if (closed) {
    const double a = signed_area(key), b = signed_area(reference);
    return a != 0.0 && b != 0.0 && (a > 0.0) != (b > 0.0);
  }
  const glm::dvec2 shift = centroid(reference) - centroid(key);
  const glm::dvec2 first = key.front() + shift, last = key.back() + shift;
  const double direct = glm::distance(first, reference.front()) + glm::distance(last, reference.back());
  const double crossed = glm::distance(first, reference.back()) + glm::distance(last, reference.front());
  return crossed < kClearlyCrossed * direct;
}

}  // namespace

Points directed_like(const Points& key, const Points& reference, bool closed) {
  if (key.size() != reference.size() || key.size() < 2 || !runs_the_other_way(key, reference, closed)) return key;
  const size_t n = key.size();
  Points backwards(n);
  for (size_t i = 0; i < n; ++i) backwards[i] = key[n - 1 - i];
  if (!closed) return backwards;
  // A closed key drawn the other way was drawn anew, so its first point says nothing: it starts where its
  // shape fits the reference's first point best (both centred and scaled alike).
  std::vector<long> offsets(n);
  for (size_t i = 0; i < n; ++i) offsets[i] = static_cast<long>(i);
  const size_t turn = static_cast<size_t>(best_rotation(normalised(reference), normalised(backwards), offsets));
  Points out(n);
  for (size_t i = 0; i < n; ++i) out[i] = backwards[(i + turn) % n];
  return out;
}

}  // namespace cmocap
