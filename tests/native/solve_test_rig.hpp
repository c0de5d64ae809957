#pragma once
// Shared fixtures for the solve tests: the small arm rig in tests/data/solve, cameras, and contours made by
// projecting known points of the segments.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cmocap/rig/kinematics.hpp"
#include "cmocap/rig/rig_io.hpp"
#include "cmocap/solve/anchoring.hpp"
#include "cmocap/solve/camera.hpp"
#include "cmocap/solve/least_squares.hpp"
#include "cmocap/solve/rotations.hpp"
#include "cmocap/solve/setup.hpp"

namespace solve_test {

inline cmocap::RigModel arm_rig() { return cmocap::load_rig(std::string(CMOCAP_SOURCE_DIR) + "/tests/data/solve/arm_rig.json"); }

// The paper's camera: orthographic onto world XY, 100 px per metre.
inline cmocap::solve::Camera ortho_camera() { return cmocap::solve::Camera::paper_orthographic(640, 480, 100.0); }

// A perspective camera 8 m above the rig looking straight down (-Z), 35 mm lens.
inline cmocap::solve::Camera perspective_camera() {
  cmocap::solve::CameraIntrinsics c;
  c.focal_length_mm = 35.0;
  c.resolution_x = 640;
  c.resolution_y = 480;
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(0.5, 0.3, 8.0, 1.0);
  return cmocap::solve::Camera(c, {m});
}

// Points of segment s in its local frame: along the axis, offset sideways by `side` in local X and Z.
inline std::vector<glm::dvec3> segment_points(const cmocap::RigModel& model, int s, int count, double side) {
  std::vector<glm::dvec3> out;
  const double len = model.segments[static_cast<size_t>(s)].length;
  for (int i = 0; i < count; ++i) {
    const double t = (i + 0.5) / count;
    out.push_back({(i % 2 ? side : -side), t * len, 0.5 * side});
  }
  return out;
}

inline std::vector<glm::dvec2> project_local(const cmocap::RigModel& model, const cmocap::Pose& pose,
                                             const cmocap::solve::Camera& cam, int frame, int s,
                                             const std::vector<glm::dvec3>& local) {
  cmocap::RigData data;
  cmocap::forward_kinematics(model, pose, data);
  const auto view = cam.view(frame);
  std::vector<glm::dvec2> out;
  for (const auto& p : local) out.push_back(view.project(glm::dvec3(data.world[static_cast<size_t>(s)] * glm::dvec4(p, 1.0))));
  return out;
}

// Anchors that are exactly the given local points (as anchoring would give in a perfectly aligned frame).
inline cmocap::solve::ContourAnchors exact_anchors(const cmocap::RigModel& model, int s,
                                                   const std::vector<glm::dvec3>& local, int frame = 0) {
  cmocap::solve::ContourAnchors a;
  a.frame = frame;
  a.rig = cmocap::solve::rig_signature(model);
  for (const auto& p : local) a.points.push_back({s, p});
  return a;
}

// The largest difference (relative to max(1, |analytic|)) between the least-squares Jacobian at `pose` and
// central differences of its residuals along every parameter column.
inline double worst_jacobian_error(const cmocap::solve::SolveContext& ctx, const cmocap::solve::FrameContours& points,
                                   const cmocap::Pose& prior, const cmocap::Pose* previous, const cmocap::Pose& pose,
                                   const cmocap::solve::LeastSquaresSettings& s) {
  using namespace cmocap::solve;
  const Linearisation lin = least_squares_linearise(ctx, 0, points, prior, previous, pose, s);
  const size_t rows = lin.residuals.size(), cols = static_cast<size_t>(lin.cols);
  double worst = 0.0;
  for (size_t c = 0; c < cols; ++c) {
    std::vector<double> step(cols, 0.0);
    const double h = 1e-6;
    cmocap::Pose plus = pose, minus = pose;
    step[c] = h;
    least_squares_retract(lin, s, step, plus);
    step[c] = -h;
    least_squares_retract(lin, s, step, minus);
    const auto rp = least_squares_linearise(ctx, 0, points, prior, previous, plus, s).residuals;
    const auto rm = least_squares_linearise(ctx, 0, points, prior, previous, minus, s).residuals;
    for (size_t r = 0; r < rows; ++r) {
      const double fd = (rp[r] - rm[r]) / (2 * h), an = lin.jacobian[r * cols + c];
      worst = std::max(worst, std::abs(fd - an) / std::max(1.0, std::abs(an)));
    }
  }
  return worst;
}

}  // namespace solve_test
