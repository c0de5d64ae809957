#include "cmocap/tracking/snake.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/edge_forces.hpp"
#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

// Difference operator of the given order (1 or 2) as rows, circular for closed contours.
cv::Mat difference_operator(int n, bool closed, int order) {
  const int rows = closed ? n : n - order;
  cv::Mat d = cv::Mat::zeros(std::max(rows, 0), n, CV_64F);
  for (int r = 0; r < rows; ++r) {
    if (order == 1) {
      d.at<double>(r, r % n) -= 1.0;
      d.at<double>(r, (r + 1) % n) += 1.0;
    } else {
      d.at<double>(r, r % n) += 1.0;
      d.at<double>(r, (r + 1) % n) -= 2.0;
      d.at<double>(r, (r + 2) % n) += 1.0;
    }
  }
  return d;
}

}  // namespace

cv::Mat internal_matrix(int n, bool closed, double elasticity, double stiffness) {
  cv::Mat a = cv::Mat::zeros(n, n, CV_64F);
  const cv::Mat d1 = difference_operator(n, closed, 1);
  if (elasticity > 0.0 && d1.rows > 0) a += elasticity * (d1.t() * d1);
  const cv::Mat d2 = difference_operator(n, closed, 2);
  if (stiffness > 0.0 && d2.rows > 0) a += stiffness * (d2.t() * d2);
  return a;
}

SnakeSystem::SnakeSystem(int n, bool closed, const SnakeSettings& s)
    : internal(internal_matrix(n, closed, s.elasticity, s.stiffness)), n_(n), closed_(closed) {
  const double step = std::max(s.step, 1e-6);
  cv::Mat system = internal + cv::Mat::eye(n, n, CV_64F) / step;
  if (!closed && s.fixed_ends)
    for (int r : {0, n - 1}) {
      system.row(r).setTo(0.0);
      system.at<double>(r, r) = 1.0;
    }
  cv::invert(system, inverse, cv::DECOMP_LU);
}

glm::dvec2 SnakeSystem::solve_row(int i, const double* x, const double* y) const {
  // Row i of inverse * (x, y), with four partial sums per coordinate (independent chains: a dense product of
  // a 200-point contour's 200 x 200 inverse per iteration is the snake's main cost, cv::gemm's overhead more).
  const double* row = inverse.ptr<double>(i);
  double sx[4] = {0.0, 0.0, 0.0, 0.0}, sy[4] = {0.0, 0.0, 0.0, 0.0};
  int j = 0;
  for (; j + 4 <= n_; j += 4)
    for (int k = 0; k < 4; ++k) sx[k] += row[j + k] * x[j + k], sy[k] += row[j + k] * y[j + k];
  for (; j < n_; ++j) sx[0] += row[j] * x[j], sy[0] += row[j] * y[j];
  return {(sx[0] + sx[1]) + (sx[2] + sx[3]), (sy[0] + sy[1]) + (sy[2] + sy[3])};
}

Points relax_snake(const Points& points, bool closed, const cv::Mat& grey, const SnakeSettings& s) {
  validate_contour(points, closed, "snake");
  const TiledMap edges(grey, 3, edge_map_margin(s.edge_sigma), [&s](const cv::Mat& padded, cv::Rect inner, cv::Mat& out) {
    compute_edge_tile(padded, inner, s.edge_sigma, s.edge_contrast, out);
  });
  return relax_snake(points, closed, edges, s, SnakeSystem(static_cast<int>(points.size()), closed, s));
}

Points relax_snake(const Points& points, bool closed, const TiledMap& edges, const SnakeSettings& s,
                   const SnakeSystem& system) {
  validate_contour(points, closed, "snake");
  const int n = static_cast<int>(points.size());
  if (!system.fits(n, closed)) throw InvalidArgument("snake: the system was made for another contour");
  if (edges.channels() != 3) throw InvalidArgument("snake: the edge map must have 3 channels (compute_edge_tile's)");
  const double step = std::max(s.step, 1e-6);
  const bool fixed = !closed && s.fixed_ends;

  // Semi-implicit system: (A + I/step) x_new = x_old/step + A x_rest + f(x_old).
  cv::Mat x(n, 2, CV_64F);
  for (int i = 0; i < n; ++i) x.at<double>(i, 0) = points[i].x, x.at<double>(i, 1) = points[i].y;
  const cv::Mat rest_term = s.rest_shape ? cv::Mat(system.internal * x) : cv::Mat::zeros(n, 2, CV_64F);

  // External force: the edge map's gradient sampled where the points are (tiles shared with other
  // contours), or its gradient vector flow diffused over a box around the contour.
  const bool external = s.edge_weight != 0.0;
  ForceField gvf;
  if (external && s.gradient_vector_flow) {
    const double reach = 3.0 * s.edge_sigma + 4.0 + s.gvf_iterations;
    const cv::Rect roi = contour_box(points, reach + s.iterations, edges.size());
    if (roi.width >= 3 && roi.height >= 3) {
      cv::Mat energy;
      edges.copy(roi, 0, energy);
      gvf = gradient_vector_flow(energy, cv::Point2d(roi.x, roi.y), s.gvf_mu, s.gvf_iterations);
    }
  }
  const cv::Size size = edges.size();
  auto force_at = [&](glm::dvec2 p) -> glm::dvec2 {
    if (s.gradient_vector_flow) {
      if (gvf.fx.empty()) return {0.0, 0.0};
      const cv::Point2d e = sample(gvf, p.x, p.y);
      return {e.x, e.y};
    }
    if (!(p.x >= 0.0 && p.y >= 0.0 && p.x <= size.width - 1 && p.y <= size.height - 1)) return {0.0, 0.0};
    float v[3];  // strength and its gradient (compute_edge_tile's channels)
    edges.bilinear(p.x, p.y, v);
    return {v[1], v[2]};
  };

  Points current = points;
  std::vector<double> rhs_x(static_cast<size_t>(n)), rhs_y(static_cast<size_t>(n));
  for (int it = 0; it < s.iterations; ++it) {
    const Points nrm = normals(current, closed);
    for (int i = 0; i < n; ++i) {
      glm::dvec2 f = s.gravity;
      if (external) {
        glm::dvec2 fe = force_at(current[i]);
        if (s.normal_external_only) fe = nrm[i] * (fe.x * nrm[i].x + fe.y * nrm[i].y);
        f += s.edge_weight * fe;
      }
      rhs_x[i] = current[i].x / step + rest_term.at<double>(i, 0) + f.x;
      rhs_y[i] = current[i].y / step + rest_term.at<double>(i, 1) + f.y;
    }
    if (fixed)
      for (int r : {0, n - 1}) rhs_x[r] = points[r].x, rhs_y[r] = points[r].y;
    for (int i = 0; i < n; ++i) current[i] = system.solve_row(i, rhs_x.data(), rhs_y.data());
  }
  return current;
}

}  // namespace cmocap
