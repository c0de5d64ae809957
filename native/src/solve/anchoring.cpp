#include "cmocap/solve/anchoring.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

#include "cmocap/core/errors.hpp"
#include "cmocap/solve/outline.hpp"

namespace cmocap::solve {

namespace {

// Squared distance from p to the 2D segment [a, b].
double distance2_to_segment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec2 d = a + t * ab - p;
  return glm::dot(d, d);
}

// The point of segment [a, b] nearest the line (o, dir): closest points of two lines, clamped to the segment.
glm::dvec3 segment_point_nearest_ray(const glm::dvec3& a, const glm::dvec3& b, const Ray& ray) {
  const glm::dvec3 u = b - a, w = a - ray.origin;
  const double uu = glm::dot(u, u), ud = glm::dot(u, ray.direction), uw = glm::dot(u, w), dw = glm::dot(ray.direction, w);
  const double denom = uu - ud * ud;  // |dir| = 1.
  double t = denom > 1e-15 * uu ? (ud * dw - uw) / denom : 0.0;
  return a + std::clamp(t, 0.0, 1.0) * u;
}

// Normalised elliptical distance of a local point from the body surface: < 1 inside, 1 on it.
double surface_measure(const Segment& seg, const glm::dvec3& p) {
  const SectionAt s = section_at(seg, std::clamp(p.y, 0.0, seg.length));
  const double dx = (p.x - s.center.x) / s.radius.x, dz = (p.z - s.center.y) / s.radius.y;
  return dx * dx + dz * dz;
}

// The ray parameter (local frame) where the ray first enters the surface, or where it comes closest to it.
// Searched on a window around `t_axis` (the ray point nearest the axis) as wide as the body is thick.
double surface_parameter(const Segment& seg, const glm::dvec3& o, const glm::dvec3& d, double t_axis) {
  double reach = 0.0;
  for (const ShapeSection& s : seg.shape)
    reach = std::max(reach, glm::length(s.center) + std::max(s.radius.x, s.radius.y));
  const int n = 96;
  const double a = t_axis - 2.0 * reach, step = 4.0 * reach / n;
  double best_t = t_axis, best_f = surface_measure(seg, o + t_axis * d);
  double previous_t = a, previous_f = surface_measure(seg, o + a * d);
  for (int i = 1; i <= n; ++i) {
    const double t = a + i * step, f = surface_measure(seg, o + t * d);
    if (f <= 1.0 && previous_f > 1.0) {
      // First entry (the ray runs from the camera): refine the crossing by bisection.
      double lo = previous_t, hi = t;
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (surface_measure(seg, o + mid * d) > 1.0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    if (f < best_f) { best_f = f; best_t = t; }
    previous_t = t;
    previous_f = f;
  }
  // No entry: a silhouette vertex; refine the closest approach by golden-section search.
  double lo = best_t - step, hi = best_t + step;
  for (int k = 0; k < 60; ++k) {
    const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
    if (surface_measure(seg, o + m1 * d) < surface_measure(seg, o + m2 * d)) hi = m2;
    else lo = m1;
  }
  return 0.5 * (lo + hi);
}

// The outline anchor of `segment` whose image is nearest `pixel`: a coarse scan of heights on both sides, then
// a golden-section refinement around the best.
Anchor nearest_outline_anchor(const Segment& segment, int index, const glm::dmat4& world, const CameraView& view,
                              const glm::dvec2& pixel) {
  const LocalEye eye = local_eye(view, world);
  auto distance2 = [&](double y, int side) {
    const glm::dvec3 p(world * glm::dvec4(outline_point(segment, y, side, eye).local, 1.0));
    const glm::dvec2 d = view.project(p) - pixel;
    return glm::dot(d, d);
  };
  const int n = 64;
  const double step = segment.length / n;
  double best_y = 0.0, best_d = std::numeric_limits<double>::infinity();
  int best_side = 1;
  for (int side : {1, -1})
    for (int i = 0; i <= n; ++i) {
      const double d = distance2(i * step, side);
      if (d < best_d) best_d = d, best_y = i * step, best_side = side;
    }
  double lo = std::max(best_y - step, 0.0), hi = std::min(best_y + step, segment.length);
  for (int k = 0; k < 50; ++k) {
    const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
    if (distance2(m1, best_side) < distance2(m2, best_side)) hi = m2;
    else lo = m1;
  }
  Anchor a;
  a.segment = index;
  a.kind = AnchorKind::Outline;
  a.along = 0.5 * (lo + hi);
  a.side = best_side;
  a.local = outline_point(segment, a.along, a.side, eye).local;
  return a;
}

}  // namespace

std::uint64_t rig_signature(const RigModel& model) {
  // FNV-1a over "name/parent;" for every segment.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::string& text) {
    for (unsigned char c : text) { h ^= c; h *= 1099511628211ull; }
  };
  for (const Segment& s : model.segments) mix(s.name + "/" + std::to_string(s.parent) + ";");
  return h;
}

std::vector<int> anchor_candidates_all(const RigModel& model) {
  std::vector<int> out(static_cast<size_t>(model.segment_count()));
  for (int i = 0; i < model.segment_count(); ++i) out[static_cast<size_t>(i)] = i;
  return out;
}

std::vector<int> anchor_candidates_supersegment(const RigModel& model, const std::string& supersegment) {
  return model.supersegments[static_cast<size_t>(model.supersegment_index(supersegment))].segments;
}

std::vector<int> anchor_candidates_segment(const RigModel& model, const std::string& segment) {
  return {model.segment_index(segment)};
}

ContourAnchors anchor_contour(const RigModel& model, const Pose& pose, const Camera& camera, int frame,
                              const std::vector<glm::dvec2>& points, const std::vector<int>& candidates,
                              AnchorDepth depth) {
  if (points.empty()) throw InvalidArgument("anchoring: the contour has no points");
  if (candidates.empty()) throw InvalidArgument("anchoring: no candidate segments");
  for (int c : candidates)
    if (c < 0 || c >= model.segment_count()) throw InvalidArgument("anchoring: candidate segment index out of range");
  for (const auto& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidArgument("anchoring: non-finite contour point");
  RigData data;
  forward_kinematics(model, pose, data);
  const CameraView view = camera.view(frame);

  struct Axis { glm::dvec3 head, tail; glm::dvec2 head_px, tail_px; };
  std::vector<Axis> axes;
  axes.reserve(candidates.size());
  for (int c : candidates) {
    Axis a{head_position(data, c), tail_position(model, data, c), {}, {}};
    a.head_px = view.project(a.head);
    a.tail_px = view.project(a.tail);
    axes.push_back(a);
  }
  ContourAnchors out;
  out.frame = frame;
  out.rig = rig_signature(model);
  out.points.reserve(points.size());
  for (const glm::dvec2& p : points) {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < axes.size(); ++k) {
      const double d = distance2_to_segment(p, axes[k].head_px, axes[k].tail_px);
      if (d < best_d) { best_d = d; best = k; }
    }
    const int seg = candidates[best];
    const Segment& segment = model.segments[static_cast<size_t>(seg)];
    if (depth == AnchorDepth::Outline && !segment.shape.empty()) {
      out.points.push_back(nearest_outline_anchor(segment, seg, data.world[static_cast<size_t>(seg)], view, p));
      continue;
    }
    const Ray ray = view.ray(p);
    const glm::dvec3 on_axis = segment_point_nearest_ray(axes[best].head, axes[best].tail, ray);
    // The vertex itself in 3D: the point of its viewing ray at the depth of the axis point.
    const double t_axis = glm::dot(on_axis - ray.origin, ray.direction);
    const glm::dmat4 to_local = glm::inverse(data.world[static_cast<size_t>(seg)]);
    const glm::dvec3 o(to_local * glm::dvec4(ray.origin, 1.0)), d(to_local * glm::dvec4(ray.direction, 0.0));
    const double t = depth == AnchorDepth::Surface && !segment.shape.empty() ? surface_parameter(segment, o, d, t_axis)
                                                                              : t_axis;
    out.points.push_back({seg, o + t * d});
  }
  return out;
}

}  // namespace cmocap::solve
