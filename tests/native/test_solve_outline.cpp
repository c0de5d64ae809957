// Outline anchors: outline points where the viewing ray grazes the body surface (checked against a surface
// normal from finite differences and a known elliptic-cylinder silhouette), anchoring onto them, the
// least-squares Jacobian of sliding anchors against finite differences, and recovery of a known pose.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "cmocap/core/errors.hpp"
#include "cmocap/rig/limits.hpp"
#include "cmocap/solve/least_squares.hpp"
#include "cmocap/solve/outline.hpp"
#include "cmocap/solve/placement.hpp"
#include "solve_test_rig.hpp"

using namespace cmocap;
using namespace cmocap::solve;
using namespace solve_test;

namespace {

// The arm rig with tapered, off-centre shapes on every segment the tests use.
RigModel shaped_arm() {
  RigModel rig = arm_rig();
  rig.segments[0].shape = {{0.0, {0.0, 0.0}, {0.15, 0.12}}, {1.0, {0.02, -0.01}, {0.12, 0.1}}};
  rig.segments[1].shape = {{0.0, {0.01, 0.0}, {0.10, 0.07}}, {0.6, {0.0, 0.02}, {0.08, 0.06}}, {1.0, {-0.01, 0.03}, {0.06, 0.05}}};
  rig.segments[2].shape = {{0.0, {0.0, 0.03}, {0.08, 0.06}}, {1.0, {0.01, 0.02}, {0.05, 0.045}}};
  rig.segments[4].shape = {{0.1, {0.0, 0.0}, {0.09, 0.11}}, {0.9, {0.02, 0.01}, {0.06, 0.07}}};
  rig.segments[5].shape = {{0.0, {0.0, 0.02}, {0.05, 0.04}}, {1.0, {0.0, 0.04}, {0.03, 0.05}}};
  return rig;
}

// A perspective camera looking at the rig obliquely, so segments are foreshortened and seen from aside.
Camera oblique_camera() {
  CameraIntrinsics c;
  c.focal_length_mm = 30.0;
  c.resolution_x = 640;
  c.resolution_y = 480;
  const glm::dvec3 eye(3.5, -2.0, 4.0), target(0.3, 0.5, 0.0);
  const glm::dvec3 z = glm::normalize(eye - target), x = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), z));
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x, 0.0);
  m[1] = glm::dvec4(glm::cross(z, x), 0.0);
  m[2] = glm::dvec4(z, 0.0);
  m[3] = glm::dvec4(eye, 1.0);
  return Camera(c, {m});
}

Pose bent(const RigModel& rig, std::mt19937& rng, double spread) {
  std::normal_distribution<double> n(0.0, spread);
  Pose p = rest_pose(rig);
  p.root_translation = {n(rng), n(rng), n(rng)};
  for (int s = 0; s < rig.segment_count(); ++s)
    p.rotations[static_cast<size_t>(s)] =
        project_to_limit(rig.segments[static_cast<size_t>(s)].limit, quat_exp({n(rng), n(rng), n(rng)}));
  return p;
}

// Outline anchors at known heights, alternating sides, on every shaped segment.
std::vector<ContourSetup> outline_setups(const RigModel& rig, int per_segment) {
  std::vector<ContourSetup> out;
  for (int s : {0, 1, 2, 4, 5}) {
    ContourSetup c;
    c.name = rig.segments[static_cast<size_t>(s)].name;
    ContourAnchors a;
    a.rig = rig_signature(rig);
    const double len = rig.segments[static_cast<size_t>(s)].length;
    for (int i = 0; i < per_segment; ++i) {
      Anchor an;
      an.segment = s;
      an.kind = AnchorKind::Outline;
      an.along = len * (0.05 + 0.9 * i / (per_segment - 1));
      an.side = i % 2 ? -1 : 1;
      a.points.push_back(an);
    }
    c.anchors.push_back(a);
    out.push_back(c);
  }
  return out;
}

}  // namespace

TEST(SolveOutline, EllipticCylinderSeenFromAboveHasItsSilhouetteAtTheXRadius) {
  // "lower" at rest, seen down -Z: the outline of an ellipse centred at (0, 0.03) with radii (0.08, 0.06) in
  // local X / Z is at x = +-0.08, z = 0.03, for both cameras (the perspective eye is far above).
  const RigModel rig = arm_rig();
  const Pose pose = rest_pose(rig);
  RigData data;
  forward_kinematics(rig, pose, data);
  const int lower = rig.segment_index("lower");
  const Segment& seg = rig.segments[static_cast<size_t>(lower)];
  const CameraView ortho = ortho_camera().view(0);
  for (int side : {1, -1}) {
    const OutlinePoint p = outline_point(seg, 0.4, side, local_eye(ortho, data.world[static_cast<size_t>(lower)]));
    EXPECT_TRUE(p.grazing);
    EXPECT_NEAR(std::abs(p.local.x), 0.08, 1e-12);
    EXPECT_NEAR(p.local.y, 0.4, 1e-12);
    EXPECT_NEAR(p.local.z, 0.03, 1e-12);
  }
  const OutlinePoint a = outline_point(seg, 0.4, 1, local_eye(ortho, data.world[static_cast<size_t>(lower)]));
  const OutlinePoint b = outline_point(seg, 0.4, -1, local_eye(ortho, data.world[static_cast<size_t>(lower)]));
  EXPECT_NEAR(a.local.x, -b.local.x, 1e-12);  // The two sides are the two edges.
}

TEST(SolveOutline, TheViewingRayGrazesTheTaperedSurface) {
  const RigModel rig = shaped_arm();
  std::mt19937 rng(3);
  for (const Camera& cam : {ortho_camera(), oblique_camera()}) {
    const CameraView view = cam.view(0);
    for (int trial = 0; trial < 20; ++trial) {
      const Pose pose = bent(rig, rng, 0.5);
      RigData data;
      forward_kinematics(rig, pose, data);
      for (int s : {1, 2, 4, 5}) {
        const Segment& seg = rig.segments[static_cast<size_t>(s)];
        const LocalEye eye = local_eye(view, data.world[static_cast<size_t>(s)]);
        for (double y : {0.13 * seg.length, 0.47 * seg.length, 0.81 * seg.length})
          for (int side : {1, -1}) {
            const OutlinePoint p = outline_point(seg, y, side, eye);
            ASSERT_TRUE(p.grazing);
            // Surface normal from central differences of (y, theta) -> point.
            auto surface = [&](double yy, double th) {
              const SectionAt sec = section_at(seg, yy);
              return glm::dvec3(sec.center.x + sec.radius.x * std::cos(th), yy, sec.center.y + sec.radius.y * std::sin(th));
            };
            const double h = 1e-6;
            const glm::dvec3 n = glm::normalize(glm::cross(surface(y + h, p.theta) - surface(y - h, p.theta),
                                                           surface(y, p.theta + h) - surface(y, p.theta - h)));
            EXPECT_LT(glm::length(surface(y, p.theta) - p.local), 1e-12);
            const glm::dvec3 ray = glm::normalize(eye.perspective ? p.local - eye.value : eye.value);
            EXPECT_LT(std::abs(glm::dot(ray, n)), 1e-7);
            EXPECT_GT(side * (n.x * ray.z - n.z * ray.x), 0.0);  // Side: sign of N . (Y x ray).
          }
      }
    }
  }
}

TEST(SolveOutline, AnchoringFindsTheOutlinePointUnderEachVertex) {
  const RigModel rig = shaped_arm();
  std::mt19937 rng(5);
  const int lower = rig.segment_index("lower");
  const Segment& seg = rig.segments[static_cast<size_t>(lower)];
  for (const Camera& cam : {ortho_camera(), oblique_camera()}) {
    const Pose pose = bent(rig, rng, 0.3);
    RigData data;
    forward_kinematics(rig, pose, data);
    const CameraView view = cam.view(0);
    const LocalEye eye = local_eye(view, data.world[static_cast<size_t>(lower)]);
    std::vector<glm::dvec2> contour;
    std::vector<double> heights;
    for (int i = 0; i < 8; ++i) {
      heights.push_back(seg.length * (0.1 + 0.1 * i));
      const glm::dvec3 local = outline_point(seg, heights.back(), i % 2 ? -1 : 1, eye).local;
      contour.push_back(view.project(glm::dvec3(data.world[static_cast<size_t>(lower)] * glm::dvec4(local, 1.0))));
    }
    const ContourAnchors anchors =
        anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_segment(rig, "lower"), AnchorDepth::Outline);
    for (size_t i = 0; i < contour.size(); ++i) {
      const Anchor& a = anchors.points[i];
      EXPECT_EQ(a.kind, AnchorKind::Outline);
      EXPECT_EQ(a.side, i % 2 ? -1 : 1) << i;
      EXPECT_NEAR(a.along, heights[i], 1e-6) << i;
      const glm::dvec2 p = view.project(place_anchor(rig, data, view, a).world);
      EXPECT_LT(glm::length(p - contour[i]), 1e-6) << i;
    }
  }
  // A segment without shape falls back to the paper's axis-depth anchor.
  const Pose pose = rest_pose(rig);
  const ContourAnchors hand = anchor_contour(rig, pose, ortho_camera(), 0, {{320.0, 100.0}},
                                             anchor_candidates_segment(rig, "hand"), AnchorDepth::Outline);
  EXPECT_EQ(hand.points[0].kind, AnchorKind::Fixed);
}

TEST(SolveOutline, SlidingAnchorJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(9);
  RigModel distributed = shaped_arm();
  distributed.supersegments[1].mode = SupersegmentMode::Distribute;
  distributed.supersegments[1].weights = {2.0, 1.0};
  for (const RigModel& rig : {shaped_arm(), distributed})
    for (const Camera& cam : {ortho_camera(), perspective_camera(), oblique_camera()}) {
      const std::vector<ContourSetup> contours = outline_setups(rig, 6);
      const SolveContext ctx(rig, cam, contours);
      const FrameContours points = project_anchors(ctx, 0, bent(rig, rng, 0.3));
      const Pose pose = bent(rig, rng, 0.3), prior = bent(rig, rng, 0.3);
      LeastSquaresSettings s;
      s.loss = RobustLoss::None;
      s.prior_weight = 2.0;
      EXPECT_LT(worst_jacobian_error(ctx, points, prior, nullptr, pose, s), 1e-5);
    }
}

TEST(SolveOutline, LeastSquaresRecoversAPoseFromOutlineContours) {
  // Outline contours of a known pose; anchors made by anchoring those outlines in another (aligned) pose.
  const RigModel rig = shaped_arm();
  std::mt19937 rng(13);
  for (const Camera& cam : {ortho_camera(), oblique_camera()}) {
    const std::vector<ContourSetup> exact = outline_setups(rig, 10);
    const SolveContext exact_ctx(rig, cam, exact);
    for (int trial = 0; trial < 3; ++trial) {
      const Pose anchor_pose = bent(rig, rng, 0.25), truth = bent(rig, rng, 0.25);
      std::vector<ContourSetup> contours = exact;
      const FrameContours at_anchor = project_anchors(exact_ctx, 0, anchor_pose);
      for (size_t c = 0; c < contours.size(); ++c)
        contours[c].anchors = {anchor_contour(rig, anchor_pose, cam, 0, at_anchor[c],
                                              {exact[c].anchors[0].points[0].segment}, AnchorDepth::Outline)};
      const SolveContext ctx(rig, cam, contours);
      const FrameContours points = project_anchors(exact_ctx, 0, truth);
      Pose start = truth;
      std::normal_distribution<double> n(0.0, 0.04);
      for (auto& q : start.rotations) q = q * quat_exp({n(rng), n(rng), n(rng)});
      LeastSquaresSettings s;
      s.prior_weight = s.translation_prior_weight = 1e-3;
      s.max_iterations = 50;
      s.tolerance = 1e-14;
      Pose pose = start;
      const LeastSquaresReport r = least_squares_frame(ctx, 0, points, truth, nullptr, pose, s);
      EXPECT_LT(r.rms_px, 1e-3) << trial;
      for (int seg : {1, 2, 4, 5})
        EXPECT_LT(rotation_angle_between(pose.rotations[static_cast<size_t>(seg)], truth.rotations[static_cast<size_t>(seg)]),
                  glm::radians(0.5)) << trial << " " << seg;
    }
  }
}

TEST(SolveOutline, BadOutlineAnchorsAreRefused) {
  const RigModel rig = shaped_arm();
  const Camera cam = ortho_camera();
  std::vector<ContourSetup> contours = outline_setups(rig, 4);
  contours[0].anchors[0].points[0].side = 0;
  EXPECT_THROW(SolveContext(rig, cam, contours), InvalidArgument);
  contours = outline_setups(rig, 4);
  contours[1].anchors[0].points[1].along = 5.0;
  EXPECT_THROW(SolveContext(rig, cam, contours), InvalidArgument);
  contours = outline_setups(rig, 4);
  contours[2].anchors[0].points[0].segment = rig.segment_index("hand");  // No shape.
  EXPECT_THROW(SolveContext(rig, cam, contours), InvalidArgument);
}
