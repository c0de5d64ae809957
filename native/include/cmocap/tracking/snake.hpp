#pragma once
// The active contour (snake) of the paper, relaxed on one frame with a semi-implicit scheme.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/tiled_map.hpp"

namespace cmocap {

// The internal-energy matrix A (N x N, CV_64F) of elasticity and stiffness for an open or closed contour:
// E_int = elasticity * sum |x_{i+1} - x_i|^2 + stiffness * sum |x_{i-1} - 2 x_i + x_{i+1}|^2 = x^T A x.
// Dense, O(n^2) memory: the reference SnakeSystem's banded form is checked against.
cv::Mat internal_matrix(int n, bool closed, double elasticity, double stiffness);

// One nonzero entry in a row of the snake's internal matrix.
struct SnakeSystemEntry {
  int column;
  double value;
};

// The semi-implicit system of one contour size and settings, (A + I/step) x = b with the fixed ends' rows
// replaced by identity rows, factorised once: a tracked contour keeps its size and settings, so every frame
// reuses it. A couples each point to two neighbours either side (round the ends of a closed contour), so the
// factors are banded, apart from the last two rows and columns where a closed contour wraps round: making the
// system and each solve cost O(n), where a dense inverse costs O(n^3) and O(n^2) (a 2 000-point contour
// took 13 s to start).
class SnakeSystem {
 public:
  SnakeSystem() = default;
  SnakeSystem(int n, bool closed, const SnakeSettings& settings);
  bool fits(int n, bool closed) const { return n_ == n && closed_ == closed; }
  // A times the columns x and y (n values each).
  void internal_times(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& ax,
                      std::vector<double>& ay) const;
  // Solves the system for the right-hand sides x and y (n values each) in place.
  void solve(std::vector<double>& x, std::vector<double>& y) const;

 private:
  static constexpr int kBand = 2;              // neighbours either side
  static constexpr int kWidth = 2 * kBand + 1;  // a band row's entries
  int n_ = 0, m_ = 0;  // m_ = n - 2: the banded block's size
  bool closed_ = false;
  // A's nonzero entries, row by row (at most 2 kBand + 1 per row; fewer where a small closed contour's
  // neighbours coincide).
  std::vector<std::vector<SnakeSystemEntry>> internal_;
  // The system M = [[P, Q], [R, S]] with P (m x m) banded: P's LU factors in its bands (unit lower part below
  // the diagonal), Z = P^-1 Q (m x 2), R (2 x m) and the inverse of S - R Z (2 x 2).
  std::vector<double> lu_, z_, r_;
  double schur_inverse_[4] = {0.0, 0.0, 0.0, 0.0};
  void solve_banded(double* v) const;               // v (m values) = P^-1 v
  void solve_one(std::vector<double>& v) const;     // v (n values) = M^-1 v
};

// Relaxes `points` on the 8-bit greyscale frame `grey` under internal, external (edge strength or its
// gradient vector flow) and gravity forces. Only a region around the contour is processed.
Points relax_snake(const Points& points, bool closed, const cv::Mat& grey, const SnakeSettings& settings);

// The same on a frame's shared edge map (compute_edge_tile with the settings' edge_sigma and edge_contrast,
// see SharedFrame::edge_map) with a system made for this contour (SnakeSystem(points.size(), closed, settings)).
// The tracking's per-step form: its settings were checked where tracking started (validate_settings), the
// form above checks them itself.
Points relax_snake(const Points& points, bool closed, const TiledMap& edges, const SnakeSettings& settings,
                   const SnakeSystem& system);

}  // namespace cmocap
