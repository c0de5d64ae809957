#include "cmocap/solve/pull.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cmocap/rig/limits.hpp"
#include "cmocap/rig/supersegments.hpp"
#include "cmocap/solve/placement.hpp"

namespace cmocap::solve {

namespace {

struct PullPoint {
  Anchor anchor;
  glm::dvec3 local;  // Where the anchor is in its segment's frame this sweep (outline anchors move between sweeps).
  glm::dvec2 target;
};

// One rotational adjustment source: the points of one pull type acting on one segment.
struct RotationGroup {
  int segment;
  PullType type;
  std::vector<int> points;
};

struct FramePlan {
  std::vector<PullPoint> points;
  std::vector<int> translation;            // Indices of translation-contour points.
  std::vector<RotationGroup> rotations;    // Sorted by segment: proximal first.
  std::vector<std::vector<int>> ik;        // Per IK contour: its point indices.
  std::vector<int> ik_chain;               // Supersegment of each IK contour.
};

FramePlan plan_frame(const SolveContext& ctx, int frame, const FrameContours& contours) {
  FramePlan plan;
  std::vector<std::vector<RotationGroup>> per_segment(static_cast<size_t>(ctx.model().segment_count()));
  for (size_t c = 0; c < contours.size(); ++c) {
    const ContourSetup& setup = ctx.contours()[c];
    const ContourAnchors& anchors = ctx.anchors_for(static_cast<int>(c), frame);
    std::vector<int> ik_points;
    for (size_t i = 0; i < contours[c].size(); ++i) {
      const int index = static_cast<int>(plan.points.size());
      const Anchor& a = anchors.points[i];
      plan.points.push_back({a, a.local, contours[c][i]});
      if (setup.ik_supersegment >= 0) { ik_points.push_back(index); continue; }
      if (setup.pull == PullType::Translation) { plan.translation.push_back(index); continue; }
      for (int s : ctx.pulled_segments(static_cast<int>(c), a.segment)) {
        auto& groups = per_segment[static_cast<size_t>(s)];
        RotationGroup* group = nullptr;
        for (auto& g : groups) if (g.type == setup.pull) group = &g;
        if (!group) { groups.push_back({s, setup.pull, {}}); group = &groups.back(); }
        group->points.push_back(index);
      }
    }
    if (setup.ik_supersegment >= 0) {
      plan.ik.push_back(std::move(ik_points));
      plan.ik_chain.push_back(setup.ik_supersegment);
    }
  }
  for (auto& groups : per_segment)
    for (auto& g : groups) plan.rotations.push_back(std::move(g));
  return plan;
}

glm::dvec3 world_of(const RigData& data, const PullPoint& p) {
  return glm::dvec3(data.world[static_cast<size_t>(p.anchor.segment)] * glm::dvec4(p.local, 1.0));
}

// Moves outline anchors to the outline of the current pose; within a sweep they act as material points.
void refresh_outline_anchors(const SolveContext& ctx, const CameraView& view, const RigData& data, FramePlan& plan) {
  for (PullPoint& p : plan.points)
    if (p.anchor.kind == AnchorKind::Outline) p.local = anchor_local(ctx.model(), data, view, p.anchor);
}

// The contour point lifted to 3D: the point of its viewing ray nearest the anchor's current position.
glm::dvec3 lifted_target(const CameraView& view, const glm::dvec2& target, const glm::dvec3& anchor) {
  const Ray ray = view.ray(target);
  return ray.origin + glm::dot(anchor - ray.origin, ray.direction) * ray.direction;
}

// theta_s = sum(theta_i r_i^2) / sum(r_i^2) about the group's axis; returns the world axis and angle.
double group_angle(const CameraView& view, const RigData& data, const FramePlan& plan, const RotationGroup& g,
                   glm::dvec3& axis) {
  const glm::dmat4& w = data.world[static_cast<size_t>(g.segment)];
  const glm::dvec3 origin(w[3]);
  const glm::dvec3 v = view.view_direction(origin);
  glm::dvec3 e(0.0);
  switch (g.type) {
    case PullType::EulerX: axis = glm::normalize(glm::dvec3(w[0])); break;
    case PullType::EulerY: axis = glm::normalize(glm::dvec3(w[1])); break;
    case PullType::EulerZ: axis = glm::normalize(glm::dvec3(w[2])); break;
    case PullType::OutOfPlane: {
      // Tilt towards or away from the camera: about the in-image axis perpendicular to the projected segment.
      const glm::dvec3 y(w[1]);
      e = y - glm::dot(y, v) * v;
      if (glm::length(e) < 1e-9) return 0.0;  // Pointing at the camera: no in-image direction.
      e = glm::normalize(e);
      axis = glm::cross(e, v);
      break;
    }
    default: axis = v; break;
  }
  double num = 0.0, den = 0.0;
  for (int i : g.points) {
    const PullPoint& p = plan.points[static_cast<size_t>(i)];
    const glm::dvec3 aw = world_of(data, p);
    const glm::dvec3 va = aw - origin, vp = lifted_target(view, p.target, aw) - origin;
    double theta, r2;
    if (g.type == PullType::OutOfPlane) {
      // Angle of the anchor in the (e, v) plane; the target fixes only its image-plane component along e,
      // so the new angle keeps the anchor on the same side of the image plane (depth sign from the pose).
      const double ae = glm::dot(va, e), av = glm::dot(va, v), pe = glm::dot(vp, e);
      r2 = ae * ae + av * av;
      if (r2 < 1e-18) continue;
      const double alpha = std::atan2(av, ae);
      const double c = std::clamp(pe / std::sqrt(r2), -1.0, 1.0);
      const double beta = std::acos(c);
      theta = (alpha >= 0.0 ? beta : -beta) - alpha;
    } else {
      const glm::dvec3 a = va - glm::dot(va, axis) * axis, b = vp - glm::dot(vp, axis) * axis;
      r2 = glm::dot(a, a);
      if (r2 < 1e-18 || glm::dot(b, b) < 1e-18) continue;
      theta = std::atan2(glm::dot(axis, glm::cross(a, b)), glm::dot(a, b));
    }
    num += theta * r2;
    den += r2;
  }
  return den > 0.0 ? num / den : 0.0;
}

void rotate_segment(const SolveContext& ctx, Pose& pose, RigData& data, int s, const glm::dvec3& axis, double angle) {
  const glm::dmat3 r(data.world[static_cast<size_t>(s)]);
  const glm::dvec3 local_axis = glm::normalize(glm::transpose(r) * axis);
  glm::dquat& q = pose.rotations[static_cast<size_t>(s)];
  q = glm::normalize(q * glm::angleAxis(angle, local_axis));
  q = glm::normalize(project_to_limit(ctx.model().segments[static_cast<size_t>(s)].limit, q));
  update_subtree(ctx, pose, data, s);
}

double rms(const CameraView& view, const RigData& data, const FramePlan& plan) {
  double sum = 0.0;
  for (const PullPoint& p : plan.points) {
    const glm::dvec2 d = view.project(world_of(data, p)) - p.target;
    sum += glm::dot(d, d);
  }
  return plan.points.empty() ? 0.0 : std::sqrt(sum / double(plan.points.size()));
}

}  // namespace

double anchor_rms_px(const SolveContext& ctx, int frame, const FrameContours& points, const Pose& pose) {
  ctx.check_frame(points, frame);
  FramePlan plan = plan_frame(ctx, frame, points);
  RigData data;
  forward_kinematics(ctx.model(), pose, data);
  const CameraView view = ctx.camera().view(frame);
  refresh_outline_anchors(ctx, view, data, plan);
  return rms(view, data, plan);
}

PullReport pull_frame(const SolveContext& ctx, int frame, const FrameContours& points, Pose& pose,
                      const PullSettings& settings) {
  ctx.check_frame(points, frame);
  check_pose(ctx.model(), pose);
  FramePlan plan = plan_frame(ctx, frame, points);
  const CameraView view = ctx.camera().view(frame);
  for (auto& q : pose.rotations) q = glm::normalize(q);
  RigData data;
  forward_kinematics(ctx.model(), pose, data);
  refresh_outline_anchors(ctx, view, data, plan);
  PullReport report;
  double previous = rms(view, data, plan);
  for (int sweep = 0; sweep < settings.max_sweeps; ++sweep) {
    if (!plan.translation.empty()) {
      glm::dvec2 delta(0.0);
      glm::dvec3 centroid(0.0);
      for (int i : plan.translation) {
        const PullPoint& p = plan.points[static_cast<size_t>(i)];
        const glm::dvec3 aw = world_of(data, p);
        delta += p.target - view.project(aw);
        centroid += aw;
      }
      const double n = double(plan.translation.size());
      pose.root_translation += view.image_offset_to_world(centroid / n, delta / n);
      update_subtree(ctx, pose, data, 0);
    }
    for (const RotationGroup& g : plan.rotations) {
      glm::dvec3 axis;
      const double angle = group_angle(view, data, plan, g, axis);
      if (angle != 0.0 && std::isfinite(angle)) rotate_segment(ctx, pose, data, g.segment, axis, angle);
    }
    for (size_t k = 0; k < plan.ik.size(); ++k) {
      // The chain's end follows the mean displacement of the contour's lifted points from their anchors.
      const Supersegment& chain = ctx.model().supersegments[static_cast<size_t>(plan.ik_chain[k])];
      glm::dvec3 shift(0.0);
      for (int i : plan.ik[k]) {
        const PullPoint& p = plan.points[static_cast<size_t>(i)];
        const glm::dvec3 aw = world_of(data, p);
        shift += lifted_target(view, p.target, aw) - aw;
      }
      shift /= double(plan.ik[k].size());
      const glm::dvec3 end = tail_position(ctx.model(), data, chain.segments.back());
      IkOptions options;
      options.max_iterations = 20;
      solve_chain_ik(ctx.model(), plan.ik_chain[k], end + shift, pose, options);
      update_subtree(ctx, pose, data, chain.segments.front());
    }
    report.sweeps = sweep + 1;
    refresh_outline_anchors(ctx, view, data, plan);
    const double now = rms(view, data, plan);
    const bool converged = std::abs(previous - now) < settings.tolerance_px;
    previous = now;
    if (converged) break;
  }
  report.rms_px = previous;
  return report;
}

}  // namespace cmocap::solve
