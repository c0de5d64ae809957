#pragma once
// Whole-body least squares (beyond the paper): Levenberg-Marquardt over the root translation and the state
// rotations of every segment that carries anchors or lies proximal to one, minimising
//   sum_c w_c rho(|project(anchor) - point|)                    (robust reprojection, px)
// + sum_s |prior_weight log(prior_s^-1 S_s)|^2 + |W (t - prior_t)|^2   (W: translation_prior_weight, and
//   depth_prior_weight along the viewing direction for a perspective camera)
// + sum_s |smoothness_weight log(previous_s^-1 S_s)|^2           (when a previous frame is given)
// with joint limits enforced by projecting every trial step onto them. Rotations are updated on the right,
// S <- S exp(delta), so delta is a rotation vector in the segment's own frame.

#include <vector>

#include "cmocap/rig/pose.hpp"
#include "cmocap/solve/context.hpp"

namespace cmocap::solve {

struct LeastSquaresReport {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double rms_px = 0.0;  // Unweighted RMS reprojection error at the end.
};

// Solves `pose` (the start, also the output) for `frame`. `previous` may be null.
LeastSquaresReport least_squares_frame(const SolveContext& ctx, int frame, const FrameContours& points,
                                       const Pose& prior, const Pose* previous, Pose& pose,
                                       const LeastSquaresSettings& settings);

// The weighted residual vector and its analytic Jacobian (row-major, rows x cols) at `pose`, with the robust
// loss's weights frozen at `pose`. Columns: root translation (3, when solved) then 3 per parameter block:
// one per active segment, or one per distribute supersegment whose joints share it (`column`, `share` per
// entry of `active`). For checks against finite differences.
struct Linearisation {
  std::vector<double> residuals;
  std::vector<double> jacobian;
  int cols = 0;
  std::vector<int> active;
  std::vector<int> column;
  std::vector<double> share;
};
Linearisation least_squares_linearise(const SolveContext& ctx, int frame, const FrameContours& points,
                                      const Pose& prior, const Pose* previous, const Pose& pose,
                                      const LeastSquaresSettings& settings);
// Applies a parameter step (same columns) without limit projection: t += d_t, S_s <- S_s exp(share_s d_block).
void least_squares_retract(const Linearisation& layout, const LeastSquaresSettings& settings,
                           const std::vector<double>& step, Pose& pose);

}  // namespace cmocap::solve
