#pragma once
// New versions of a contour in other frames (paper 4.1): copy, constant-velocity extrapolation and
// interpolation between key frames, or carried along by another contour's motion. Tracking then refines them.

#include "cmocap/contours/contour.hpp"

namespace cmocap {

// The contour at frame `target`, assuming each point moves at constant velocity through its positions at
// frames `frame_a` (older) and `frame_b` (newer). Throws InvalidArgument for different sizes or equal frames.
Points extrapolate_contour(const Points& at_a, int frame_a, const Points& at_b, int frame_b, int target);

// The contour at frame `target` between key frames `frame_a` and `frame_b`, each point linearly interpolated.
// Throws InvalidArgument for different sizes, equal frames or a target outside [frame_a, frame_b].
Points interpolate_contour(const Points& at_a, int frame_a, const Points& at_b, int frame_b, int target);

// `points` moved the way a nearby contour moved from `from` to `to` (the same contour's points at two frames):
// each point by a Gaussian-weighted mean of the displacements of the contour's points nearest it, over a width
// of half the larger of the contour's median point spacing and the point's distance to its nearest point. A
// point on the contour so moves with its two neighbours there; one further off with the contour's motion
// around it. Throws InvalidArgument for an empty contour or different sizes of `from` and `to`.
Points carried_along(const Points& from, const Points& to, const Points& points);

}  // namespace cmocap
