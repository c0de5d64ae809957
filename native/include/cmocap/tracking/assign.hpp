#pragma once
// Putting a contour's points onto a newly found closed boundary in order, keeping their spacing.

#include <vector>

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// Moves each point of the closed contour `predicted` onto the closed polyline `boundary` (same orientation),
// choosing positions in order along the boundary by dynamic programming: each point stays near its predicted
// position while the distance between neighbours stays near a target (weighted by `spacing_weight`,
// dimensionless): their predicted distance blended towards even spacing along the boundary by `even_spacing`
// (0..1). Points never swap order, so they cannot bunch up or cross. Each point looks at most `max_window`
// boundary samples (a quarter point spacing each) either side of where its place along the contour maps to; the
// cost grows with its square.
Points assign_in_order(const Points& predicted, const Points& boundary, double spacing_weight, double even_spacing,
                       int max_window = 64);

// The k in [0, m) (m = samples.size()) that minimises the sum over i of |predicted[i] - samples[(k + offsets[i])
// mod m]|^2, offsets in [0, m]; the lowest such k. Every k is tried, each sum stopped once it is no better
// than the best so far; for large contours the k are tried in the order a subsample of the points ranks
// them, which finds the same k after far fewer sums (every sum taken whole is added up alike).
long best_rotation(const Points& predicted, const Points& samples, const std::vector<long>& offsets);

}  // namespace cmocap
