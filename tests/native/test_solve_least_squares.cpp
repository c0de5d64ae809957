// Least squares: analytic Jacobian against finite differences, exact recovery of a known pose from perfect
// contours, robustness to outliers, limits after every solve, and the whole-clip entry point.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <random>

#include "cmocap/core/errors.hpp"
#include "cmocap/rig/limits.hpp"
#include "cmocap/solve/least_squares.hpp"
#include "cmocap/solve/pull.hpp"
#include "cmocap/solve/solve.hpp"
#include "solve_test_rig.hpp"

using namespace cmocap;
using namespace cmocap::solve;
using namespace solve_test;

namespace {

// One contour per segment (except the root), each vertex anchored exactly.
std::vector<ContourSetup> all_contours(const RigModel& rig, int per_segment = 6) {
  std::vector<ContourSetup> out;
  for (int s = 0; s < rig.segment_count(); ++s) {
    ContourSetup c;
    c.name = rig.segments[static_cast<size_t>(s)].name;
    c.anchors.push_back(exact_anchors(rig, s, segment_points(rig, s, per_segment, 0.06)));
    out.push_back(c);
  }
  return out;
}

FrameContours project_all(const RigModel& rig, const Pose& pose, const Camera& cam, const std::vector<ContourSetup>& cs) {
  FrameContours out;
  for (const auto& c : cs) {
    std::vector<glm::dvec3> local;
    for (const auto& a : c.anchors[0].points) local.push_back(a.local);
    out.push_back(project_local(rig, pose, cam, 0, c.anchors[0].points[0].segment, local));
  }
  return out;
}

Pose random_pose_within_limits(const RigModel& rig, std::mt19937& rng, double spread) {
  std::normal_distribution<double> n(0.0, spread);
  Pose p = rest_pose(rig);
  p.root_translation = {n(rng), n(rng), 0.0};
  for (int s = 0; s < rig.segment_count(); ++s)
    p.rotations[static_cast<size_t>(s)] =
        project_to_limit(rig.segments[static_cast<size_t>(s)].limit, quat_exp({n(rng), n(rng), n(rng)}));
  return p;
}

}  // namespace

TEST(SolveLeastSquares, AnalyticJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  // The arm rig, and a copy whose leg chain is a distribute supersegment (one shared parameter block).
  RigModel distributed = arm_rig();
  distributed.supersegments[1].mode = SupersegmentMode::Distribute;
  distributed.supersegments[1].weights = {2.0, 1.0};
  for (const RigModel& rig : {arm_rig(), distributed})
  for (const Camera& cam : {ortho_camera(), perspective_camera()}) {
    const std::vector<ContourSetup> contours = all_contours(rig);
    const SolveContext ctx(rig, cam, contours);
    const Pose truth = random_pose_within_limits(rig, rng, 0.3);
    const FrameContours points = project_all(rig, truth, cam, contours);
    const Pose pose = random_pose_within_limits(rig, rng, 0.3);
    const Pose prior = random_pose_within_limits(rig, rng, 0.3);
    const Pose previous = random_pose_within_limits(rig, rng, 0.3);
    LeastSquaresSettings s;
    s.loss = RobustLoss::None;
    s.prior_weight = 3.0;
    s.smoothness_weight = 1.5;
    const Linearisation lin = least_squares_linearise(ctx, 0, points, prior, &previous, pose, s);
    const bool shared = rig.supersegments[1].mode == SupersegmentMode::Distribute;
    ASSERT_EQ(static_cast<size_t>(lin.cols), 3u + 3u * rig.segment_count() - (shared ? 3u : 0u));
    EXPECT_LT(worst_jacobian_error(ctx, points, prior, &previous, pose, s), 1e-5);
  }
}

TEST(SolveLeastSquares, RecoversAKnownPoseFromPerfectContours) {
  const RigModel rig = arm_rig();
  std::mt19937 rng(11);
  const std::vector<ContourSetup> contours = all_contours(rig);
  for (const Camera& cam : {ortho_camera(), perspective_camera()}) {
    const SolveContext ctx(rig, cam, contours);
    for (int trial = 0; trial < 5; ++trial) {
      const Pose truth = random_pose_within_limits(rig, rng, 0.25);
      const FrameContours points = project_all(rig, truth, cam, contours);
      // Start and prior: the truth disturbed by ~5 degrees per joint (orthographic views have mirrored
      // local minima further out).
      Pose start = truth;
      std::normal_distribution<double> n(0.0, 0.05);
      for (auto& q : start.rotations) q = q * quat_exp({n(rng), n(rng), n(rng)});
      LeastSquaresSettings s;
      s.prior_weight = 1e-4;
      s.translation_prior_weight = 1e-4;
      s.max_iterations = 50;
      s.tolerance = 1e-14;
      Pose pose = start;
      const LeastSquaresReport r = least_squares_frame(ctx, 0, points, start, nullptr, pose, s);
      EXPECT_LT(r.rms_px, 1e-3) << trial;
      EXPECT_LT(r.final_cost, r.initial_cost);
      for (int seg = 0; seg < rig.segment_count(); ++seg) {
        EXPECT_TRUE(within_limit(rig.segments[static_cast<size_t>(seg)].limit, pose.rotations[static_cast<size_t>(seg)], 1e-7));
        EXPECT_LT(glm::degrees(rotation_angle_between(pose.rotations[static_cast<size_t>(seg)],
                                                      truth.rotations[static_cast<size_t>(seg)])), 0.05);
      }
    }
  }
}

TEST(SolveLeastSquares, CauchyLossIgnoresOutliers) {
  const RigModel rig = arm_rig();
  std::mt19937 rng(5);
  const std::vector<ContourSetup> contours = all_contours(rig, 10);
  const Camera cam = ortho_camera();
  const SolveContext ctx(rig, cam, contours);
  const Pose truth = random_pose_within_limits(rig, rng, 0.2);
  FrameContours points = project_all(rig, truth, cam, contours);
  for (auto& c : points) c[3] += glm::dvec2(40.0, -35.0);  // One gross outlier per contour.
  Pose start = truth;
  for (auto& q : start.rotations) q = q * quat_exp({0.05, -0.05, 0.05});
  auto error = [&](RobustLoss loss) {
    LeastSquaresSettings s;
    s.loss = loss;
    s.prior_weight = 1e-3;
    s.max_iterations = 60;
    Pose pose = start;
    least_squares_frame(ctx, 0, points, start, nullptr, pose, s);
    double worst = 0.0;
    for (int seg = 1; seg < rig.segment_count(); ++seg)
      worst = std::max(worst, rotation_angle_between(pose.rotations[static_cast<size_t>(seg)],
                                                     truth.rotations[static_cast<size_t>(seg)]));
    return glm::degrees(worst);
  };
  const double plain = error(RobustLoss::None), robust = error(RobustLoss::Cauchy);
  EXPECT_LT(robust, 1.0);
  EXPECT_LT(robust, 0.2 * plain);
}

TEST(SolveLeastSquares, SolveMotionBeatsInterpolationAndKeepsKeys) {
  const RigModel rig = arm_rig();
  const Camera cam = ortho_camera();
  const std::vector<ContourSetup> contours = all_contours(rig);
  const SolveContext ctx(rig, cam, contours);
  // Ground truth: the elbow bends 0 -> 90 deg with an ease (not what squad between two keys gives).
  const int frames = 11;
  std::vector<FrameContours> obs;
  std::vector<Pose> truth;
  for (int f = 0; f < frames; ++f) {
    Pose p = rest_pose(rig);
    const double t = f / 10.0;
    p.rotations[2] = glm::angleAxis(glm::radians(90.0) * t * t, glm::dvec3(0, 0, 1));
    p.rotations[1] = glm::angleAxis(glm::radians(30.0) * std::sin(3.0 * t), glm::dvec3(0, 0, 1));
    truth.push_back(p);
    obs.push_back(project_all(rig, p, cam, contours));
  }
  Motion keys(0, 2, rig.segment_count());
  set_pose(keys, 0, truth.front());
  set_pose(keys, 1, truth.back());
  SolveSettings s;
  double err[3] = {0, 0, 0};
  const SolveMethod methods[3] = {SolveMethod::Interpolation, SolveMethod::Pull, SolveMethod::LeastSquares};
  for (int m = 0; m < 3; ++m) {
    s.method = methods[m];
    SolveStats stats;
    const Motion out = solve_motion(ctx, {0, 10}, keys, 0, obs, s, &stats);
    ASSERT_EQ(out.frame_count, frames);
    EXPECT_LT(rotation_angle_between(out.rotation(10, 2), truth.back().rotations[2]), 1e-9);  // Key kept.
    for (int f = 0; f < frames; ++f) err[m] += rotation_angle_between(out.rotation(f, 2), truth[static_cast<size_t>(f)].rotations[2]);
    if (s.method == SolveMethod::LeastSquares) {
      for (double rms : stats.rms_px) EXPECT_LT(rms, 0.5);
    }
  }
  EXPECT_GT(err[0], 0.05);
  EXPECT_LT(err[1], 0.3 * err[0]);
  EXPECT_LT(err[2], 0.3 * err[0]);
}

TEST(SolveLeastSquares, FootContactHoldsAPlantedFootOnTheGround) {
  const RigModel rig = arm_rig();
  // The body is lifted so the foot tail (rest: 1.6 below the body) is near z = 0, jittering slightly.
  const int frames = 12;
  Motion m(0, frames, rig.segment_count());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> jitter(-0.003, 0.003);
  for (int f = 0; f < frames; ++f) {
    Pose p = rest_pose(rig);
    p.root_translation = {0.0, 0.0, 0.0};
    // Rig's leg points down world -Y; rotate the whole rig so "down" is -Z: use body rotation about X.
    p.rotations[0] = glm::angleAxis(glm::radians(90.0), glm::dvec3(1, 0, 0));
    p.root_translation = {jitter(rng), jitter(rng), 1.6 - 0.01 + jitter(rng)};
    set_pose(m, f, p);
  }
  FootContactSettings s;
  s.enabled = true;
  s.feet = {rig.segment_index("foot")};
  s.height_tolerance = 0.03;
  s.speed_tolerance = 0.02;
  EXPECT_EQ(clean_up_foot_contacts(rig, m, s), 1);
  RigData data;
  glm::dvec3 first(0.0);
  for (int f = 0; f < frames; ++f) {
    forward_kinematics(rig, pose_at(m, f), data);
    const glm::dvec3 tail = tail_position(rig, data, rig.segment_index("foot"));
    EXPECT_NEAR(tail.z, 0.0, 1e-4);
    if (f == 0) first = tail;
    EXPECT_LT(glm::length(tail - first), 1e-4);
  }
  s.feet = {rig.segment_index("upper")};  // No supersegment ends there.
  EXPECT_THROW(clean_up_foot_contacts(rig, m, s), InvalidArgument);
}

TEST(SolveLeastSquares, DepthPriorWeighsOnlyTheRootShiftAlongTheViewingRay) {
  // At a pose whose anchors project onto the contour points and whose rotations equal the prior's, the only
  // residuals left are the translation prior's W dt: |W dt|^2 = w^2 |dt across|^2 + w_depth^2 (dt . v)^2 for a
  // perspective camera (v from its centre to the prior's root), w^2 |dt|^2 for an orthographic one.
  const RigModel rig = arm_rig();
  std::mt19937 rng(5);
  const std::vector<ContourSetup> contours = all_contours(rig);
  const Pose pose = random_pose_within_limits(rig, rng, 0.3);
  Pose prior = pose;
  const glm::dvec3 dt(0.07, -0.04, 0.11);
  prior.root_translation -= dt;
  RigData data;
  forward_kinematics(rig, prior, data);
  const glm::dvec3 v = glm::normalize(head_position(data, 0) - glm::dvec3(0.5, 0.3, 8.0));  // perspective_camera().
  LeastSquaresSettings s;
  s.loss = RobustLoss::None;
  s.translation_prior_weight = 2.0;
  s.depth_prior_weight = 50.0;
  for (const Camera& cam : {ortho_camera(), perspective_camera()}) {
    const SolveContext ctx(rig, cam, contours);
    const FrameContours points = project_all(rig, pose, cam, contours);
    const Linearisation lin = least_squares_linearise(ctx, 0, points, prior, nullptr, pose, s);
    double sum = 0.0;
    for (double r : lin.residuals) sum += r * r;
    const double along = glm::dot(dt, v), across2 = glm::dot(dt, dt) - along * along;
    const double expected = cam.view(0).perspective() ? 4.0 * across2 + 2500.0 * along * along : 4.0 * glm::dot(dt, dt);
    EXPECT_NEAR(sum, expected, 1e-9 * expected);
  }
  s.depth_prior_weight = -1.0;
  const SolveContext ctx(rig, perspective_camera(), contours);
  Pose out = pose;
  EXPECT_THROW(least_squares_frame(ctx, 0, project_all(rig, pose, perspective_camera(), contours), prior, nullptr, out, s),
               InvalidArgument);
}
