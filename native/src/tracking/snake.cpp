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

namespace {

// Adds D^T D of the difference operator of the given order (1 or 2; circular when closed) to
// `add(row, column, value)`, one operator row at a time.
template <typename Add>
void add_difference_gram(int n, bool closed, int order, const Add& add) {
  static const double first[] = {-1.0, 1.0}, second[] = {1.0, -2.0, 1.0};
  const double* c = order == 1 ? first : second;
  const int rows = closed ? n : n - order;
  for (int r = 0; r < rows; ++r)
    for (int a = 0; a <= order; ++a)
      for (int b = 0; b <= order; ++b) add((r + a) % n, (r + b) % n, c[a] * c[b]);
}

// Adds to rows[i]'s entry in column j (made if it is not there yet).
auto adder(std::vector<std::vector<SnakeSystemEntry>>& rows) {
  return [&rows](int i, int j, double v) {
    for (SnakeSystemEntry& e : rows[static_cast<size_t>(i)])
      if (e.column == j) return void(e.value += v);
    rows[static_cast<size_t>(i)].push_back({j, v});
  };
}

}  // namespace

SnakeSystem::SnakeSystem(int n, bool closed, const SnakeSettings& s) : n_(n), m_(std::max(0, n - 2)), closed_(closed) {
  // A = elasticity D1^T D1 + stiffness D2^T D2: the operators' integer entries first, then scaled and summed
  // in that order (the values internal_matrix's products give).
  std::vector<std::vector<SnakeSystemEntry>> elastic(static_cast<size_t>(n)), stiff(static_cast<size_t>(n));
  if (s.elasticity > 0.0) add_difference_gram(n, closed, 1, adder(elastic));
  if (s.stiffness > 0.0) add_difference_gram(n, closed, 2, adder(stiff));
  internal_.assign(static_cast<size_t>(n), {});
  for (int i = 0; i < n; ++i) {
    for (const SnakeSystemEntry& e : elastic[static_cast<size_t>(i)]) adder(internal_)(i, e.column, s.elasticity * e.value);
    for (const SnakeSystemEntry& e : stiff[static_cast<size_t>(i)]) adder(internal_)(i, e.column, s.stiffness * e.value);
  }

  // The system's entries: A + I/step, the fixed ends' rows identity rows.
  const double step = std::max(s.step, 1e-6);
  const bool fixed = !closed && s.fixed_ends;
  const auto entry = [&](int i, int j) {
    if (fixed && (i == 0 || i == n - 1)) return i == j ? 1.0 : 0.0;
    double v = i == j ? 1.0 / step : 0.0;
    for (const SnakeSystemEntry& e : internal_[static_cast<size_t>(i)])
      if (e.column == j) v += e.value;
    return v;
  };
  const auto band = [&](int i, int j) -> double& { return lu_[static_cast<size_t>(i) * kWidth + static_cast<size_t>(j - i + kBand)]; };
  // P's LU factors without pivoting (A + I/step is symmetric positive definite; an identity row needs none):
  // banded matrices keep their band.
  lu_.assign(static_cast<size_t>(m_) * kWidth, 0.0);
  for (int i = 0; i < m_; ++i)
    for (int j = std::max(0, i - kBand); j <= std::min(m_ - 1, i + kBand); ++j) band(i, j) = entry(i, j);
  for (int c = 0; c < m_; ++c)
    for (int r = c + 1; r <= std::min(c + kBand, m_ - 1); ++r) {
      const double l = band(r, c) / band(c, c);
      band(r, c) = l;
      for (int j = c + 1; j <= std::min(c + kBand, m_ - 1); ++j) band(r, j) -= l * band(c, j);
    }
  // The border: Z = P^-1 Q, R, and the inverse of the Schur complement S - R Z.
  z_.assign(static_cast<size_t>(m_) * 2, 0.0);
  r_.assign(static_cast<size_t>(m_) * 2, 0.0);
  double schur[4];
  for (int c = 0; c < 2; ++c) {
    std::vector<double> column(static_cast<size_t>(m_));
    for (int i = 0; i < m_; ++i) column[static_cast<size_t>(i)] = entry(i, m_ + c);
    solve_banded(column.data());
    for (int i = 0; i < m_; ++i) z_[static_cast<size_t>(i) * 2 + c] = column[static_cast<size_t>(i)];
  }
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < m_; ++j) r_[static_cast<size_t>(r) * m_ + j] = entry(m_ + r, j);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      double v = entry(m_ + r, m_ + c);
      for (int j = 0; j < m_; ++j) v -= r_[static_cast<size_t>(r) * m_ + j] * z_[static_cast<size_t>(j) * 2 + c];
      schur[r * 2 + c] = v;
    }
  const double det = schur[0] * schur[3] - schur[1] * schur[2];
  schur_inverse_[0] = schur[3] / det, schur_inverse_[1] = -schur[1] / det;
  schur_inverse_[2] = -schur[2] / det, schur_inverse_[3] = schur[0] / det;
}

void SnakeSystem::solve_banded(double* v) const {
  const auto band = [&](int i, int j) { return lu_[static_cast<size_t>(i) * kWidth + static_cast<size_t>(j - i + kBand)]; };
  for (int r = 0; r < m_; ++r)
    for (int c = std::max(0, r - kBand); c < r; ++c) v[r] -= band(r, c) * v[c];
  for (int r = m_ - 1; r >= 0; --r) {
    for (int j = r + 1; j <= std::min(m_ - 1, r + kBand); ++j) v[r] -= band(r, j) * v[j];
    v[r] /= band(r, r);
  }
}

void SnakeSystem::solve_one(std::vector<double>& v) const {
  // [P Q; R S] [x1; x2] = [b1; b2]: y = P^-1 b1 (in place of b1), x2 = (S - R Z)^-1 (b2 - R y), x1 = y - Z x2.
  double* y = v.data();
  solve_banded(y);
  double t[2];
  for (int r = 0; r < 2; ++r) {
    t[r] = v[static_cast<size_t>(m_ + r)];
    for (int j = 0; j < m_; ++j) t[r] -= r_[static_cast<size_t>(r) * m_ + j] * y[j];
  }
  const double x2[2] = {schur_inverse_[0] * t[0] + schur_inverse_[1] * t[1], schur_inverse_[2] * t[0] + schur_inverse_[3] * t[1]};
  for (int i = 0; i < m_; ++i) y[i] = y[i] - z_[static_cast<size_t>(i) * 2] * x2[0] - z_[static_cast<size_t>(i) * 2 + 1] * x2[1];
  v[static_cast<size_t>(m_)] = x2[0];
  v[static_cast<size_t>(m_ + 1)] = x2[1];
}

void SnakeSystem::solve(std::vector<double>& x, std::vector<double>& y) const {
  solve_one(x);
  solve_one(y);
}

void SnakeSystem::internal_times(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& ax,
                                 std::vector<double>& ay) const {
  ax.assign(static_cast<size_t>(n_), 0.0);
  ay.assign(static_cast<size_t>(n_), 0.0);
  for (int i = 0; i < n_; ++i)
    for (const SnakeSystemEntry& e : internal_[static_cast<size_t>(i)]) {
      ax[static_cast<size_t>(i)] += e.value * x[static_cast<size_t>(e.column)];
      ay[static_cast<size_t>(i)] += e.value * y[static_cast<size_t>(e.column)];
    }
}

Points relax_snake(const Points& points, bool closed, const cv::Mat& grey, const SnakeSettings& s) {
  validate_contour(points, closed, "snake");
  validate_snake_settings(s, "snake: settings.");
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
  std::vector<double> rest_x(static_cast<size_t>(n), 0.0), rest_y(static_cast<size_t>(n), 0.0);
  if (s.rest_shape) {
    std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = points[i].x, y[static_cast<size_t>(i)] = points[i].y;
    system.internal_times(x, y, rest_x, rest_y);
  }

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
      rhs_x[i] = current[i].x / step + rest_x[i] + f.x;
      rhs_y[i] = current[i].y / step + rest_y[i] + f.y;
    }
    if (fixed)
      for (int r : {0, n - 1}) rhs_x[r] = points[r].x, rhs_y[r] = points[r].y;
    system.solve(rhs_x, rhs_y);
    for (int i = 0; i < n; ++i) current[i] = {rhs_x[i], rhs_y[i]};
  }
  return current;
}

}  // namespace cmocap
