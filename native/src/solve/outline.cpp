#include "cmocap/solve/outline.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace cmocap::solve {

namespace {

// Surface terms at (y, theta) given cos and sin of theta: the point, d/dtheta, and the normal
// N = dp/dy x dp/dtheta with dN/dtheta.
struct SurfaceTerms {
  glm::dvec3 p, p_theta, n, n_theta;
};

SurfaceTerms surface_terms(const SectionAt& s, double y, double c, double sn) {
  const double rx = s.radius.x, rz = s.radius.y;
  const double gx = s.d_center.x + s.d_radius.x * c, gz = s.d_center.y + s.d_radius.y * sn;  // dp/dy x and z.
  SurfaceTerms t;
  t.p = {s.center.x + rx * c, y, s.center.y + rz * sn};
  t.p_theta = {-rx * sn, 0.0, rz * c};
  t.n = {rz * c, -gz * rx * sn - gx * rz * c, rx * sn};
  t.n_theta = {-rz * sn,
               -(s.d_center.y * rx * c + 2.0 * s.d_radius.y * rx * sn * c) +
                   (s.d_center.x * rz * sn + 2.0 * s.d_radius.x * rz * c * sn),
               rx * c};
  return t;
}

// The viewing direction at a surface point (eye towards the point).
glm::dvec3 view_at(const LocalEye& eye, const glm::dvec3& p) { return eye.perspective ? p - eye.value : eye.value; }

// Which side of the outline a point with normal n lies on: sign of n . (Y x w).
double side_measure(const glm::dvec3& n, const glm::dvec3& w) { return n.x * w.z - n.z * w.x; }

}  // namespace

SectionAt section_at(const Segment& seg, double y) {
  const auto& sec = seg.shape;
  const double t = y / seg.length;
  SectionAt out;
  if (t <= sec.front().t || sec.size() == 1) {
    out.center = sec.front().center, out.radius = sec.front().radius;
    return out;
  }
  if (t >= sec.back().t) {
    out.center = sec.back().center, out.radius = sec.back().radius;
    return out;
  }
  size_t k = 1;
  while (sec[k].t < t) ++k;
  const double span = sec[k].t - sec[k - 1].t;
  if (!(span > 1e-12)) {
    out.center = sec[k].center, out.radius = sec[k].radius;
    return out;
  }
  const double u = (t - sec[k - 1].t) / span;
  out.center = sec[k - 1].center + u * (sec[k].center - sec[k - 1].center);
  out.radius = sec[k - 1].radius + u * (sec[k].radius - sec[k - 1].radius);
  out.d_center = (sec[k].center - sec[k - 1].center) / (span * seg.length);
  out.d_radius = (sec[k].radius - sec[k - 1].radius) / (span * seg.length);
  return out;
}

OutlinePoint outline_point(const Segment& segment, double y, int side, const LocalEye& eye) {
  const SectionAt s = section_at(segment, y);
  const double rx = s.radius.x, rz = s.radius.y;
  // Start from the grazing point of the untapered elliptic cylinder: A cos + B sin = -C in closed form.
  double a, b, c0;
  if (eye.perspective) {
    a = rz * (s.center.x - eye.value.x), b = rx * (s.center.y - eye.value.z), c0 = rx * rz;
  } else {
    a = rz * eye.value.x, b = rx * eye.value.z, c0 = 0.0;
  }
  const double r = std::hypot(a, b);
  OutlinePoint out;
  out.grazing = r > c0 * (1.0 + 1e-9) && r > 1e-12 * (rx + rz) * glm::length(eye.value) + 1e-300;
  // theta = phi +- spread with cos(phi) = a / r, cos(spread) = -c0 / r, all from sines and cosines (no trig).
  const double cp = r > 0.0 ? a / r : 1.0, sp = r > 0.0 ? b / r : 0.0;
  const double cs = out.grazing ? std::clamp(-c0 / r, -1.0, 1.0) : 0.0, ss = std::sqrt(1.0 - cs * cs);
  double c = cp * cs - sp * ss, sn = sp * cs + cp * ss;
  SurfaceTerms t = surface_terms(s, y, c, sn);
  if (side_measure(t.n, view_at(eye, t.p)) * side < 0.0) {
    c = cp * cs + sp * ss, sn = sp * cs - cp * ss;
    t = surface_terms(s, y, c, sn);
  }
  // Newton on the tapered surface's grazing condition g = w . N = 0 (dg/dtheta = w . dN/dtheta since
  // dw/dtheta = dp/dtheta is orthogonal to N), turning (cos, sin) by each step. Kept at the start if it would
  // leave the side; a step under 1e-10 rad (1e-11 of the radius) is not taken.
  const bool tapered = s.d_center != glm::dvec2(0.0) || s.d_radius != glm::dvec2(0.0);
  if (out.grazing && tapered) {
    double uc = c, us = sn;
    SurfaceTerms u = t;
    for (int it = 0; it < 8; ++it) {
      const glm::dvec3 w = view_at(eye, u.p);
      const double g = glm::dot(w, u.n), dg = glm::dot(w, u.n_theta);
      if (!(std::abs(dg) > 0.0)) break;
      const double step = std::clamp(g / dg, -0.5, 0.5);
      if (std::abs(step) < 1e-10) break;
      const double cd = std::cos(step), sd = std::sin(step);
      const double nc = uc * cd + us * sd, ns = us * cd - uc * sd;  // theta - step.
      uc = nc, us = ns;
      u = surface_terms(s, y, uc, us);
    }
    if (std::isfinite(uc) && std::isfinite(us) && side_measure(u.n, view_at(eye, u.p)) * side > 0.0)
      c = uc, sn = us, t = u;
  }
  const double theta = std::atan2(sn, c);
  out.theta = theta;
  out.local = t.p;
  out.d_theta_point = t.p_theta;
  if (out.grazing) {
    // Implicit function theorem on g(theta, eye) = 0: dtheta/deye = -(dg/deye) / (dg/dtheta).
    const double dg = glm::dot(view_at(eye, t.p), t.n_theta);
    const glm::dvec3 dg_eye = eye.perspective ? -t.n : t.n;
    if (std::abs(dg) > 1e-14 * glm::length(t.n) * glm::length(eye.value)) out.d_eye_theta = -dg_eye / dg;
  }
  return out;
}

LocalEye local_eye(const CameraView& view, const glm::dmat4& world) {
  const glm::dmat3 rt = glm::transpose(glm::dmat3(world));
  const glm::dvec3 origin(world[3]);
  LocalEye eye;
  eye.perspective = view.perspective();
  eye.value = eye.perspective ? rt * (glm::dvec3(view.camera_to_world()[3]) - origin) : rt * view.view_direction(origin);
  return eye;
}

}  // namespace cmocap::solve
