#pragma once
// Where an anchor is in a pose: a fixed anchor is a material point of its segment; an outline anchor is the
// outline point of its segment's shape at its height and side, for the current pose and camera.

#include <glm/vec3.hpp>

#include "cmocap/rig/kinematics.hpp"
#include "cmocap/solve/anchoring.hpp"
#include "cmocap/solve/camera.hpp"
#include "cmocap/solve/context.hpp"

namespace cmocap::solve {

struct PlacedAnchor {
  glm::dvec3 world{0.0};
  bool slides = false;           // An outline anchor with a grazing ray: it moves over the surface.
  glm::dvec3 slide{0.0};         // World d position / d theta.
  glm::dvec3 eye_gradient{0.0};  // World d theta / d eye: the local gradient turned into world axes.
};

// `data` holds the world transforms of the pose (forward_kinematics).
PlacedAnchor place_anchor(const RigModel& model, const RigData& data, const CameraView& view, const Anchor& anchor);

// Only the position, in the anchor's segment frame.
glm::dvec3 anchor_local(const RigModel& model, const RigData& data, const CameraView& view, const Anchor& anchor);

// The image positions of every contour's anchors of `frame` in `pose` (one list per contour).
FrameContours project_anchors(const SolveContext& ctx, int frame, const Pose& pose);

}  // namespace cmocap::solve
