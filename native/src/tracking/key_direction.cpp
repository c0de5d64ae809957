#include "cmocap/tracking/key_direction.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "cmocap/tracking/assign.hpp"

namespace cmocap {

namespace {

// An open key runs the other way when its ends lie nearer reference's other ends than this share of the
// distances to the same ends (a leg turning by up to about 140 degrees between two keys does not).
constexpr double kClearlyCrossed = 0.5;
// A closed key runs the other way when its shape, numbered backwards, fits at least this much better; one
// running the same way starts elsewhere when it fits this much better turned by at least kFarTurn of its points.
constexpr double kClearlyBetter = 0.5;
constexpr double kFarTurn = 0.125;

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

// The sum of squared distances between `reference`'s points and `key`'s turned to fit them best (both
// normalised), and that turn.
std::pair<double, size_t> best_fit(const Points& reference, const Points& key) {
  const size_t n = key.size();
  std::vector<long> offsets(n);
  for (size_t i = 0; i < n; ++i) offsets[i] = static_cast<long>(i);
  const size_t turn = static_cast<size_t>(best_rotation(reference, key, offsets));
  double cost = 0.0;
  for (size_t i = 0; i < n; ++i) cost += glm::dot(reference[i] - key[(i + turn) % n], reference[i] - key[(i + turn) % n]);
  return {cost, turn};
}

// Open: whether `key`'s ends lie clearly nearer reference's other ends (both centred).
bool open_runs_the_other_way(const Points& key, const Points& reference) {
  const glm::dvec2 shift = centroid(reference) - centroid(key);
  const glm::dvec2 first = key.front() + shift, last = key.back() + shift;
  const double direct = glm::distance(first, reference.front()) + glm::distance(last, reference.back());
  const double crossed = glm::distance(first, reference.back()) + glm::distance(last, reference.front());
  return crossed < kClearlyCrossed * direct;
}

// `points` numbered from its point `turn`.
Points numbered_from(const Points& points, size_t turn) {
  Points out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = points[(i + turn) % points.size()];
  return out;
}

// `key` (running reference's way) numbered from the point that fits reference's first best when that is
// clearly better and far round (a key drawn anew from another start), else as it is: points slid a little
// along the outline by a user stay theirs. `shape` is reference normalised.
Points started_like(const Points& key, const Points& shape) {
  const size_t n = key.size();
  const Points turned = normalised(key);
  const auto [best, turn] = best_fit(shape, turned);
  const size_t far = std::min(turn, n - turn);
  if (static_cast<double>(far) < kFarTurn * static_cast<double>(n)) return key;
  double as_given = 0.0;
  for (size_t i = 0; i < n; ++i) as_given += glm::dot(shape[i] - turned[i], shape[i] - turned[i]);
  return best < kClearlyBetter * as_given ? numbered_from(key, turn) : key;
}

}  // namespace

Points directed_like(const Points& key, const Points& reference, bool closed) {
  if (key.size() != reference.size() || key.size() < 2) return key;
  const Points backwards(key.rbegin(), key.rend());
  if (!closed) return open_runs_the_other_way(key, reference) ? backwards : key;
  // Closed: its area's sign says which way a simple contour runs, but a tangled one (points snapped onto both
  // sides of a post) can have either; then the shape must fit clearly better backwards too, each way turned to
  // fit best.
  const double a = signed_area(key), b = signed_area(reference);
  if (a == 0.0 || b == 0.0) return key;
  const Points shape = normalised(reference);
  if ((a > 0.0) == (b > 0.0)) return started_like(key, shape);
  const auto [reversed, turn] = best_fit(shape, normalised(backwards));
  if (!(is_simple(key) && is_simple(reference)) && !(reversed < kClearlyBetter * best_fit(shape, normalised(key)).first))
    return key;
  // Drawn the other way, it was drawn anew, so its first point says nothing: it starts where it fits the
  // reference's first point best.
  return numbered_from(backwards, turn);
}

}  // namespace cmocap
