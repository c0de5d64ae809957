#pragma once
// The active contour (snake) of the paper, relaxed on one frame with a semi-implicit scheme.

#include <opencv2/core/mat.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/tiled_map.hpp"

namespace cmocap {

// The internal-energy matrix A (N x N, CV_64F) of elasticity and stiffness for an open or closed contour:
// E_int = elasticity * sum |x_{i+1} - x_i|^2 + stiffness * sum |x_{i-1} - 2 x_i + x_{i+1}|^2 = x^T A x.
cv::Mat internal_matrix(int n, bool closed, double elasticity, double stiffness);

// The semi-implicit system of one contour size and settings, (A + I/step) inverted once: a tracked contour
// keeps its size and settings, so every frame reuses it.
struct SnakeSystem {
  SnakeSystem() = default;
  SnakeSystem(int n, bool closed, const SnakeSettings& settings);
  bool fits(int n, bool closed) const { return n_ == n && closed_ == closed; }
  cv::Mat internal;  // A
  cv::Mat inverse;   // (A + I/step)^-1, with the fixed ends' rows replaced by identity rows
  // Point i of inverse * (x, y): the next positions from the right-hand sides' two columns (n values each).
  glm::dvec2 solve_row(int i, const double* x, const double* y) const;
 private:
  int n_ = 0;
  bool closed_ = false;
};

// Relaxes `points` on the 8-bit greyscale frame `grey` under internal, external (edge strength or its
// gradient vector flow) and gravity forces. Only a region around the contour is processed.
Points relax_snake(const Points& points, bool closed, const cv::Mat& grey, const SnakeSettings& settings);

// The same on a frame's shared edge map (compute_edge_tile with the settings' edge_sigma and edge_contrast,
// see SharedFrame::edge_map) with a system made for this contour (SnakeSystem(points.size(), closed, settings)).
Points relax_snake(const Points& points, bool closed, const TiledMap& edges, const SnakeSettings& settings,
                   const SnakeSystem& system);

}  // namespace cmocap
