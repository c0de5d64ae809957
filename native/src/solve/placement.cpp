#include "cmocap/solve/placement.hpp"

#include <glm/mat3x3.hpp>

#include "cmocap/solve/outline.hpp"

namespace cmocap::solve {

namespace {

// The outline point of an outline anchor in the current pose, seen from the camera.
OutlinePoint outline_of(const RigModel& model, const RigData& data, const CameraView& view, const Anchor& anchor) {
  const size_t s = static_cast<size_t>(anchor.segment);
  return outline_point(model.segments[s], anchor.along, anchor.side, local_eye(view, data.world[s]));
}

}  // namespace

PlacedAnchor place_anchor(const RigModel& model, const RigData& data, const CameraView& view, const Anchor& anchor) {
  const glm::dmat4& w = data.world[static_cast<size_t>(anchor.segment)];
  PlacedAnchor out;
  if (anchor.kind != AnchorKind::Outline) {
    out.world = glm::dvec3(w * glm::dvec4(anchor.local, 1.0));
    return out;
  }
  const OutlinePoint p = outline_of(model, data, view, anchor);
  const glm::dmat3 r(w);
  out.world = glm::dvec3(w * glm::dvec4(p.local, 1.0));
  out.slides = p.grazing;
  out.slide = r * p.d_theta_point;
  out.eye_gradient = r * p.d_eye_theta;
  return out;
}

glm::dvec3 anchor_local(const RigModel& model, const RigData& data, const CameraView& view, const Anchor& anchor) {
  if (anchor.kind != AnchorKind::Outline) return anchor.local;
  return outline_of(model, data, view, anchor).local;
}

FrameContours project_anchors(const SolveContext& ctx, int frame, const Pose& pose) {
  RigData data;
  forward_kinematics(ctx.model(), pose, data);
  const CameraView view = ctx.camera().view(frame);
  FrameContours out(ctx.contours().size());
  for (size_t c = 0; c < out.size(); ++c)
    for (const Anchor& a : ctx.anchors_for(static_cast<int>(c), frame).points)
      out[c].push_back(view.project(place_anchor(ctx.model(), data, view, a).world));
  return out;
}

}  // namespace cmocap::solve
