#include "cmocap/contours/subdivide.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace cmocap {

size_t Subdivision::dense_size() const {
  size_t n = closed ? 0 : 1;
  for (int p : pieces) n += static_cast<size_t>(p);
  return n;
}

Points Subdivision::apply(const Points& given) const {
  Points out;
  out.reserve(dense_size());
  const size_t n = given.size();
  for (size_t i = 0; i < pieces.size(); ++i) {
    const glm::dvec2 a = given[i], b = given[(i + 1) % n];
    for (int k = 0; k < pieces[i]; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces[i]));
  }
  if (!closed) out.push_back(given.back());
  return out;
}

Subdivision subdivision_for(const std::vector<const Points*>& versions, bool closed, double max_spacing) {
  Subdivision s;
  s.closed = closed;
  const size_t n = versions.empty() ? 0 : versions.front()->size();
  const size_t edges = closed ? n : (n > 0 ? n - 1 : 0);
  // Each edge's longest version.
  std::vector<double> longest(edges, 0.0);
  for (const Points* v : versions)
    for (size_t i = 0; i < edges; ++i) longest[i] = std::max(longest[i], glm::distance((*v)[i], (*v)[(i + 1) % n]));
  double spacing = max_spacing;
  const auto pieces_of = [&](double length) {
    return spacing > 0.0 ? std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9))) : 1;
  };
  if (spacing > 0.0) {
    // Too many points for the spacing (a long contour, or far-flung points): widen it to fit the cap.
    double total = 0.0;
    for (double l : longest) total += l;
    const double cap = static_cast<double>(kMaxSubdividedPoints) - static_cast<double>(edges) - 1.0;
    if (cap <= 0.0) spacing = 0.0;
    else if (total / spacing > cap) spacing = total / cap;
  }
  s.pieces.resize(edges);
  for (size_t i = 0; i < edges; ++i) s.pieces[i] = pieces_of(longest[i]);
  return s;
}

}  // namespace cmocap
