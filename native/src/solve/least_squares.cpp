#include "cmocap/solve/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <opencv2/core/hal/hal.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/rig/limits.hpp"
#include "cmocap/solve/placement.hpp"
#include "cmocap/solve/rotations.hpp"

namespace cmocap::solve {

namespace {

struct Target {
  Anchor anchor;
  glm::dvec2 pixel;
  double weight;  // Contour weight.
};

// The per-frame problem: targets, parameter layout and the reference poses.
struct Problem {
  const SolveContext& ctx;
  CameraView view;
  std::vector<Target> targets;
  std::vector<int> active;       // Segments moved by the parameters, index order.
  std::vector<int> column;       // Per segment: first column of its parameter block, or -1.
  std::vector<double> share;     // Per segment: its share of the block's rotation (1 unless distributed).
  int translation_cols = 0;      // 3 when the root translation is solved.
  int cols = 0;
  glm::dvec3 depth_axis{0.0};    // Perspective: the viewing direction at the prior's root (unit).
  const Pose& prior;
  const Pose* previous;
  const LeastSquaresSettings& settings;
};

Problem make_problem(const SolveContext& ctx, int frame, const FrameContours& points, const Pose& prior,
                     const Pose* previous, const LeastSquaresSettings& settings) {
  ctx.check_frame(points, frame);
  check_pose(ctx.model(), prior);
  if (previous) check_pose(ctx.model(), *previous);
  for (double w : {settings.prior_weight, settings.translation_prior_weight, settings.depth_prior_weight,
                   settings.smoothness_weight, settings.loss_scale_px})
    if (!(w >= 0.0) || !std::isfinite(w)) throw InvalidArgument("least squares: weights must be finite and >= 0");
  if (settings.loss != RobustLoss::None && !(settings.loss_scale_px > 0.0))
    throw InvalidArgument("least squares: loss_scale_px must be > 0");
  Problem p{ctx, ctx.camera().view(frame), {}, {}, {}, {}, 0, 0, {}, prior, previous, settings};
  const int n = ctx.model().segment_count();
  std::vector<char> is_active(static_cast<size_t>(n), 0);
  for (size_t c = 0; c < points.size(); ++c) {
    const ContourAnchors& anchors = ctx.anchors_for(static_cast<int>(c), frame);
    const double w = ctx.contours()[c].weight;
    for (size_t i = 0; i < points[c].size(); ++i) {
      const Anchor& a = anchors.points[i];
      p.targets.push_back({a, points[c][i], w});
      for (int s : ctx.chain(a.segment)) is_active[static_cast<size_t>(s)] = 1;
    }
  }
  p.translation_cols = settings.solve_root_translation ? 3 : 0;
  if (p.translation_cols && p.view.perspective()) {
    RigData prior_data;
    forward_kinematics(ctx.model(), prior, prior_data);
    p.depth_axis = glm::normalize(p.view.view_direction(head_position(prior_data, 0)));
  }
  p.column.assign(static_cast<size_t>(n), -1);
  p.share.assign(static_cast<size_t>(n), 1.0);
  // A distribute supersegment with any active joint becomes one block over all its joints.
  std::vector<int> group(static_cast<size_t>(n), -1);
  if (settings.distribute_supersegments)
    for (size_t k = 0; k < ctx.model().supersegments.size(); ++k) {
      const Supersegment& ss = ctx.model().supersegments[k];
      if (ss.mode != SupersegmentMode::Distribute) continue;
      bool any = false;
      for (int s : ss.segments) any = any || is_active[static_cast<size_t>(s)];
      if (!any) continue;
      double total = 0.0;
      for (double w : ss.weights) total += w;
      for (size_t i = 0; i < ss.segments.size(); ++i) {
        const size_t s = static_cast<size_t>(ss.segments[i]);
        group[s] = static_cast<int>(k);
        is_active[s] = 1;
        p.share[s] = ss.weights[i] / total;
      }
    }
  p.cols = p.translation_cols;
  std::vector<int> group_column(ctx.model().supersegments.size(), -1);
  for (int s = 0; s < n; ++s) {
    if (!is_active[static_cast<size_t>(s)]) continue;
    p.active.push_back(s);
    const int g = group[static_cast<size_t>(s)];
    if (g >= 0 && group_column[static_cast<size_t>(g)] >= 0) {
      p.column[static_cast<size_t>(s)] = group_column[static_cast<size_t>(g)];
      continue;
    }
    p.column[static_cast<size_t>(s)] = p.cols;
    if (g >= 0) group_column[static_cast<size_t>(g)] = p.cols;
    p.cols += 3;
  }
  return p;
}

double robust_weight(RobustLoss loss, double e, double k) {
  switch (loss) {
    case RobustLoss::Huber: return e <= k ? 1.0 : k / e;
    case RobustLoss::Cauchy: return 1.0 / (1.0 + (e / k) * (e / k));
    default: return 1.0;
  }
}

double robust_cost(RobustLoss loss, double e, double k) {
  switch (loss) {
    case RobustLoss::Huber: return e <= k ? 0.5 * e * e : k * (e - 0.5 * k);
    case RobustLoss::Cauchy: return 0.5 * k * k * std::log1p((e / k) * (e / k));
    default: return 0.5 * e * e;
  }
}

// Visits every residual of the problem at `pose`. Point residuals come in x/y pairs sharing columns:
//   sink.point(rx, ry, cols, dx, dy, count, weight)   weight = contour weight * robust weight (IRLS)
//   sink.row(r, first_col, d3)                         a prior or smoothness row on 3 consecutive columns
// Derivatives are of the unweighted residual; the sink applies the weight.
template <class Sink>
void visit_residuals(const Problem& p, const Pose& pose, const RigData& data, Sink& sink) {
  constexpr bool kDerivatives = Sink::kDerivatives;
  std::vector<int> cols;
  std::vector<double> dx, dy;
  const bool perspective = p.view.perspective();
  const glm::dvec3 eye = perspective ? glm::dvec3(p.view.camera_to_world()[3]) : glm::dvec3(0.0);
  for (const Target& t : p.targets) {
    const PlacedAnchor placed = place_anchor(p.ctx.model(), data, p.view, t.anchor);
    const glm::dvec3& world = placed.world;
    glm::dvec3 jx, jy;
    const glm::dvec2 r = (kDerivatives ? p.view.project(world, jx, jy) : p.view.project(world)) - t.pixel;
    cols.clear(); dx.clear(); dy.clear();
    if (!kDerivatives) {
      const double e = glm::length(r);
      sink.point(r.x, r.y, nullptr, nullptr, nullptr, 0, 0.0, t.weight, e);
      continue;
    }
    // An outline anchor also slides by d theta = K . d eye (K its eye gradient): a rotation w about a head h
    // moves the eye, seen from the segment, by -(w x (eye - h)) (perspective) or -(w x view) (orthographic),
    // so d theta / d w = K x a with a = eye - h or the view direction; a root shift t gives d theta = -K . t.
    const double mx = placed.slides ? glm::dot(jx, placed.slide) : 0.0;
    const double my = placed.slides ? glm::dot(jy, placed.slide) : 0.0;
    const glm::dvec3& k_eye = placed.eye_gradient;
    const glm::dvec3 view = perspective || !placed.slides ? glm::dvec3(0.0) : p.view.view_direction(world);
    for (int k = 0; k < p.translation_cols; ++k) {
      cols.push_back(k);
      dx.push_back(jx[k] - (perspective ? mx * k_eye[k] : 0.0));
      dy.push_back(jy[k] - (perspective ? my * k_eye[k] : 0.0));
    }
    for (int s : p.ctx.chain(t.anchor.segment)) {
      const glm::dmat4& w = data.world[static_cast<size_t>(s)];
      const glm::dmat3 rt = glm::transpose(glm::dmat3(w));
      const glm::dvec3 c = world - glm::dvec3(w[3]);
      const double share = p.share[static_cast<size_t>(s)];
      glm::dvec3 ux = glm::cross(c, jx), uy = glm::cross(c, jy);
      if (placed.slides) {
        const glm::dvec3 d_theta = glm::cross(k_eye, perspective ? eye - glm::dvec3(w[3]) : view);
        ux += mx * d_theta;
        uy += my * d_theta;
      }
      const glm::dvec3 gx = share * (rt * ux), gy = share * (rt * uy);
      const int col = p.column[static_cast<size_t>(s)];
      // Joints of one distributed block are consecutive on the chain: their derivatives add up.
      const bool same_block = !cols.empty() && cols.back() == col + 2;
      for (int k = 0; k < 3; ++k) {
        if (same_block) {
          dx[dx.size() - 3 + static_cast<size_t>(k)] += gx[k];
          dy[dy.size() - 3 + static_cast<size_t>(k)] += gy[k];
        } else {
          cols.push_back(col + k);
          dx.push_back(gx[k]);
          dy.push_back(gy[k]);
        }
      }
    }
    const double e = glm::length(r);
    sink.point(r.x, r.y, cols.data(), dx.data(), dy.data(), cols.size(),
               t.weight * robust_weight(p.settings.loss, e, p.settings.loss_scale_px), t.weight, e);
  }
  auto rotation_rows = [&](const Pose& reference, double weight) {
    if (weight <= 0.0) return;
    for (int s : p.active) {
      const glm::dvec3 phi = quat_log(glm::inverse(reference.rotations[static_cast<size_t>(s)]) *
                                      pose.rotations[static_cast<size_t>(s)]);
      const glm::dmat3 j = kDerivatives ? inverse_right_jacobian(phi) * p.share[static_cast<size_t>(s)] : glm::dmat3(0.0);
      for (int row = 0; row < 3; ++row) {
        const glm::dvec3 d(j[0][row], j[1][row], j[2][row]);
        sink.row(weight * phi[row], p.column[static_cast<size_t>(s)], weight * d);
      }
    }
  };
  rotation_rows(p.prior, p.settings.prior_weight);
  if (p.previous) rotation_rows(*p.previous, p.settings.smoothness_weight);
  if (p.translation_cols) {
    // W (t - prior_t) with W = w (I - v v^T) + w_depth v v^T (v the depth axis): a perspective camera sees
    // the root's depth only through the image scale, which turning limbs out of the image plane mimics, so
    // depth gets its own, stronger prior. Orthographic depth is invisible: the translation prior alone pins it.
    const double w = p.settings.translation_prior_weight;
    const double wd = p.view.perspective() ? p.settings.depth_prior_weight : w;
    if (w > 0.0 || wd > 0.0) {
      const glm::dvec3 dt = pose.root_translation - p.prior.root_translation, v = p.depth_axis;
      for (int k = 0; k < 3; ++k) {
        glm::dvec3 d = (wd - w) * v[k] * v;  // Row k of the symmetric W.
        d[k] += w;
        sink.row(glm::dot(d, dt), 0, d);
      }
    }
  }
}

// Accumulates the Gauss-Newton system J^T W J and J^T W r.
struct NormalEquations {
  static constexpr bool kDerivatives = true;
  int n;
  std::vector<double> h, g;
  double cost = 0.0;
  explicit NormalEquations(int cols) : n(cols), h(static_cast<size_t>(cols) * cols, 0.0), g(static_cast<size_t>(cols), 0.0) {}
  void point(double rx, double ry, const int* cols, const double* dx, const double* dy, size_t m, double w,
             double, double) {
    for (size_t a = 0; a < m; ++a) {
      const size_t ca = static_cast<size_t>(cols[a]);
      g[ca] += w * (dx[a] * rx + dy[a] * ry);
      double* row = &h[ca * static_cast<size_t>(n)];
      const double wx = w * dx[a], wy = w * dy[a];
      for (size_t b = 0; b <= a; ++b) row[cols[b]] += wx * dx[b] + wy * dy[b];
    }
  }
  void row(double r, int col, const glm::dvec3& d) {
    for (int a = 0; a < 3; ++a) {
      g[static_cast<size_t>(col + a)] += d[a] * r;
      for (int b = 0; b <= a; ++b) h[static_cast<size_t>((col + a) * n + col + b)] += d[a] * d[b];
    }
  }
};

// The robust cost only: the visitor skips every derivative.
struct CostSink {
  static constexpr bool kDerivatives = false;
  const Problem& p;
  double cost = 0.0, squared_px = 0.0;
  size_t count = 0;
  void point(double, double, const int*, const double*, const double*, size_t, double, double contour_weight,
             double e) {
    cost += contour_weight * robust_cost(p.settings.loss, e, p.settings.loss_scale_px);
    squared_px += e * e;
    ++count;
  }
  void row(double r, int, const glm::dvec3&) { cost += 0.5 * r * r; }
};

struct DenseSink {
  static constexpr bool kDerivatives = true;
  int cols;
  std::vector<double> residuals, jacobian;
  void point(double rx, double ry, const int* c, const double* dx, const double* dy, size_t m, double w, double,
             double) {
    const double s = std::sqrt(w);
    for (const auto& [r, d] : {std::pair{rx, dx}, std::pair{ry, dy}}) {
      residuals.push_back(s * r);
      jacobian.resize(jacobian.size() + static_cast<size_t>(cols), 0.0);
      double* row = &jacobian[jacobian.size() - static_cast<size_t>(cols)];
      for (size_t a = 0; a < m; ++a) row[c[a]] += s * d[a];
    }
  }
  void row(double r, int col, const glm::dvec3& d) {
    residuals.push_back(r);
    jacobian.resize(jacobian.size() + static_cast<size_t>(cols), 0.0);
    double* row = &jacobian[jacobian.size() - static_cast<size_t>(cols)];
    for (int a = 0; a < 3; ++a) row[col + a] = d[a];
  }
};

void retract(const Problem& p, const std::vector<double>& step, Pose& pose, bool enforce_limits) {
  for (int k = 0; k < p.translation_cols; ++k) pose.root_translation[k] += step[static_cast<size_t>(k)];
  for (int s : p.active) {
    const size_t c = static_cast<size_t>(p.column[static_cast<size_t>(s)]);
    glm::dquat& q = pose.rotations[static_cast<size_t>(s)];
    q = glm::normalize(q * quat_exp(p.share[static_cast<size_t>(s)] * glm::dvec3(step[c], step[c + 1], step[c + 2])));
    if (enforce_limits) q = glm::normalize(project_to_limit(p.ctx.model().segments[static_cast<size_t>(s)].limit, q));
  }
}

CostSink evaluate(const Problem& p, const Pose& pose, RigData& data) {
  forward_kinematics(p.ctx.model(), pose, data);
  CostSink sink{p};
  visit_residuals(p, pose, data, sink);
  return sink;
}

}  // namespace

LeastSquaresReport least_squares_frame(const SolveContext& ctx, int frame, const FrameContours& points,
                                       const Pose& prior, const Pose* previous, Pose& pose,
                                       const LeastSquaresSettings& settings) {
  check_pose(ctx.model(), pose);
  const Problem p = make_problem(ctx, frame, points, prior, previous, settings);
  Pose current = pose;
  for (auto& q : current.rotations) q = glm::normalize(q);
  for (int s : p.active)
    current.rotations[static_cast<size_t>(s)] =
        glm::normalize(project_to_limit(ctx.model().segments[static_cast<size_t>(s)].limit,
                                        current.rotations[static_cast<size_t>(s)]));
  RigData data;
  CostSink start = evaluate(p, current, data);
  LeastSquaresReport report;
  report.initial_cost = start.cost;
  double cost = start.cost, squared = start.squared_px;
  double lambda = 1e-4;
  const size_t n = static_cast<size_t>(p.cols);
  std::vector<double> a(n * n), step(n);
  Pose trial = current;
  RigData trial_data;
  for (int it = 0; it < settings.max_iterations && n > 0; ++it) {
    forward_kinematics(ctx.model(), current, data);
    NormalEquations ne(p.cols);
    visit_residuals(p, current, data, ne);
    bool accepted = false;
    double new_cost = cost;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      // Marquardt damping on the diagonal; the lower triangle holds the system (Cholesky64f reads it).
      for (size_t r = 0; r < n; ++r) {
        for (size_t c = 0; c <= r; ++c) a[r * n + c] = a[c * n + r] = ne.h[r * n + c];
        a[r * n + r] += lambda * ne.h[r * n + r] + 1e-9;
        step[r] = -ne.g[r];
      }
      if (!cv::hal::Cholesky64f(a.data(), n * sizeof(double), static_cast<int>(n), step.data(), sizeof(double), 1)) {
        lambda *= 10.0;
        continue;
      }
      trial = current;
      retract(p, step, trial, true);
      const CostSink t = evaluate(p, trial, trial_data);
      if (t.cost < cost) {
        accepted = true;
        new_cost = t.cost;
        squared = t.squared_px;
        current = trial;
        lambda = std::max(lambda * 0.3, 1e-7);
      } else {
        lambda *= 8.0;
      }
    }
    report.iterations = it + 1;
    if (!accepted) break;
    const double decrease = cost - new_cost;
    cost = new_cost;
    if (decrease <= settings.tolerance * std::max(cost, 1e-12)) break;
  }
  report.final_cost = cost;
  report.rms_px = p.targets.empty() ? 0.0 : std::sqrt(squared / double(p.targets.size()));
  pose = current;
  return report;
}

Linearisation least_squares_linearise(const SolveContext& ctx, int frame, const FrameContours& points,
                                      const Pose& prior, const Pose* previous, const Pose& pose,
                                      const LeastSquaresSettings& settings) {
  check_pose(ctx.model(), pose);
  const Problem p = make_problem(ctx, frame, points, prior, previous, settings);
  RigData data;
  forward_kinematics(ctx.model(), pose, data);
  DenseSink sink{p.cols, {}, {}};
  visit_residuals(p, pose, data, sink);
  Linearisation out;
  out.residuals = std::move(sink.residuals);
  out.jacobian = std::move(sink.jacobian);
  out.cols = p.cols;
  out.active = p.active;
  for (int s : p.active) {
    out.column.push_back(p.column[static_cast<size_t>(s)]);
    out.share.push_back(p.share[static_cast<size_t>(s)]);
  }
  return out;
}

void least_squares_retract(const Linearisation& layout, const LeastSquaresSettings& settings,
                           const std::vector<double>& step, Pose& pose) {
  if (step.size() != static_cast<size_t>(layout.cols)) throw InvalidArgument("retract: step size mismatch");
  if (settings.solve_root_translation)
    for (int k = 0; k < 3; ++k) pose.root_translation[k] += step[static_cast<size_t>(k)];
  for (size_t i = 0; i < layout.active.size(); ++i) {
    const size_t c = static_cast<size_t>(layout.column[i]);
    glm::dquat& q = pose.rotations[static_cast<size_t>(layout.active[i])];
    q = glm::normalize(q * quat_exp(layout.share[i] * glm::dvec3(step[c], step[c + 1], step[c + 2])));
  }
}

}  // namespace cmocap::solve
