// Anchoring in an aligned frame: anchors project exactly onto their contour points, on the nearest segment.
#include <gtest/gtest.h>

#include "cmocap/core/errors.hpp"
#include "solve_test_rig.hpp"

using namespace cmocap;
using namespace cmocap::solve;
using namespace solve_test;

namespace {

Pose bent_pose(const RigModel& rig) {
  Pose pose = rest_pose(rig);
  pose.root_translation = {0.2, -0.1, 0.05};
  pose.rotations[1] = quat_exp({0.1, 0.0, glm::radians(20.0)});
  pose.rotations[2] = quat_exp({0.2, 0.0, glm::radians(40.0)});
  return pose;
}

}  // namespace

TEST(SolveAnchoring, AnchorsProjectOntoTheContourAndPickTheNearestSegment) {
  const RigModel rig = arm_rig();
  const Pose pose = bent_pose(rig);
  const int lower = rig.segment_index("lower");
  for (const Camera& cam : {ortho_camera(), perspective_camera()}) {
    std::vector<glm::dvec3> local;
    for (int i = 0; i < 8; ++i) local.push_back({0.04 * (i % 2 ? 1 : -1), 0.15 + 0.07 * i, 0.03});
    const auto contour = project_local(rig, pose, cam, 0, lower, local);
    const ContourAnchors anchors = anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_all(rig), AnchorDepth::Axis);
    ASSERT_EQ(anchors.points.size(), contour.size());
    EXPECT_EQ(anchors.rig, rig_signature(rig));
    RigData data;
    forward_kinematics(rig, pose, data);
    for (size_t i = 0; i < contour.size(); ++i) {
      EXPECT_EQ(anchors.points[i].segment, lower);
      const glm::dvec3 w(data.world[static_cast<size_t>(lower)] * glm::dvec4(anchors.points[i].local, 1.0));
      const glm::dvec2 p = cam.view(0).project(w);
      EXPECT_NEAR(p.x, contour[i].x, 1e-9);
      EXPECT_NEAR(p.y, contour[i].y, 1e-9);
      // Depth from the axis: the anchor lies on the axis' depth, not the true point's (local z = 0.03).
      EXPECT_NEAR(glm::length(glm::dvec2(anchors.points[i].local.x, anchors.points[i].local.z)),
                  glm::length(glm::dvec2(local[i].x, 0.0)), 0.02);
    }
  }
}

TEST(SolveAnchoring, CandidateSetsRestrictTheSegment) {
  const RigModel rig = arm_rig();
  const Pose pose = bent_pose(rig);
  const Camera cam = ortho_camera();
  const auto contour = project_local(rig, pose, cam, 0, rig.segment_index("lower"), {{0, 0.4, 0}});
  const ContourAnchors one = anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_segment(rig, "hand"));
  EXPECT_EQ(one.points[0].segment, rig.segment_index("hand"));
  const ContourAnchors chain = anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_supersegment(rig, "legchain"));
  EXPECT_TRUE(chain.points[0].segment == rig.segment_index("leg") || chain.points[0].segment == rig.segment_index("foot"));
  EXPECT_THROW(anchor_candidates_segment(rig, "tail"), InvalidArgument);
  EXPECT_THROW(anchor_candidates_supersegment(rig, "neck"), InvalidArgument);
  EXPECT_THROW(anchor_contour(rig, pose, cam, 0, {{std::nan(""), 1.0}}, {0}), InvalidArgument);
  EXPECT_THROW(anchor_contour(rig, pose, cam, 0, {}, {0}), InvalidArgument);
}

TEST(SolveAnchoring, SurfaceDepthPutsAnchorsOnTheBody) {
  // "lower" is an elliptic cylinder (radii 0.08 along X, 0.06 along Z, centre offset 0.03 along Z). Seen down
  // -Z (its local Z), a silhouette vertex lies at local (+-0.08, y, 0.03) and a vertex over the body on the
  // front surface (largest z). The paper's axis depth puts both at z = 0.
  const RigModel rig = arm_rig();
  const int lower = rig.segment_index("lower");
  const Pose pose = rest_pose(rig);
  const Camera cam = ortho_camera();
  const std::vector<glm::dvec3> truth{{0.08, 0.3, 0.03}, {-0.08, 0.5, 0.03}, {0.04, 0.4, 0.03 + 0.06 * std::sqrt(0.75)}};
  const auto contour = project_local(rig, pose, cam, 0, lower, truth);
  const ContourAnchors surface =
      anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_segment(rig, "lower"), AnchorDepth::Surface);
  const ContourAnchors axis = anchor_contour(rig, pose, cam, 0, contour, anchor_candidates_segment(rig, "lower"), AnchorDepth::Axis);
  for (size_t i = 0; i < truth.size(); ++i) {
    EXPECT_LT(glm::length(surface.points[i].local - truth[i]), 1e-6) << i;
    EXPECT_NEAR(axis.points[i].local.z, 0.0, 1e-9) << i;
  }
}
