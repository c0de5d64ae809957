#pragma once
// Putting a contour's points onto a newly found closed boundary in order, keeping their spacing.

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

}  // namespace cmocap
