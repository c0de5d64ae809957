#pragma once
// Points added between a contour's own so that no edge is longer than a spacing: a contour drawn with a few
// points is tracked through as many as its length needs, and its own points are picked back out after.

#include <cstddef>
#include <vector>

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// How each edge of a contour (point i to i + 1, and the last to the first when closed) is cut into equal pieces.
struct Subdivision {
  bool closed = true;
  std::vector<int> pieces;  // per edge, each at least 1

  size_t given_size() const { return closed ? pieces.size() : pieces.size() + 1; }
  size_t dense_size() const;
  // `given` (given_size() points) with each edge cut into its pieces; the given points keep their places.
  Points apply(const Points& given) const;
  // The given points' entries of a subdivided contour's per-point values (dense_size() of them).
  template <typename T>
  std::vector<T> pick(const std::vector<T>& dense) const {
    std::vector<T> out;
    out.reserve(given_size());
    size_t at = 0;
    for (size_t i = 0; i < given_size(); ++i) {
      out.push_back(dense[at]);
      if (i < pieces.size()) at += static_cast<size_t>(pieces[i]);
    }
    return out;
  }
};

// The most points a subdivided contour has: beyond it the spacing is widened (far-flung points would cost
// without bound).
constexpr size_t kMaxSubdividedPoints = 2000;

// The subdivision for a contour given as `versions` (its start and its keys, with the same number of points;
// px): each edge cut into as many pieces as its longest version needs for pieces no longer than
// `max_spacing` px (0 or less: none cut), the same for every version so that they keep one point count.
Subdivision subdivision_for(const std::vector<const Points*>& versions, bool closed, double max_spacing);

}  // namespace cmocap
