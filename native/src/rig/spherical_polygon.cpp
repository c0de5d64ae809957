#include "cmocap/rig/spherical_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include <glm/geometric.hpp>

#include "cmocap/core/errors.hpp"

namespace cmocap {

namespace {

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

double orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::dot(glm::cross(a, b), c);
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// Whether the minor arcs ab and cd cross at an interior point (all four orientations agree).
bool arcs_cross(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const int acb = -sign(orient(a, b, c));
  const int bda = sign(orient(a, b, d));
  if (acb == 0 || acb != bda) return false;
  const int cbd = -sign(orient(c, d, b));
  if (cbd != acb) return false;
  return sign(orient(c, d, a)) == acb;
}

// Nearest point to p on the minor arc from a to b whose unit plane normal is n.
glm::dvec3 nearest_on_arc(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& n) {
  const glm::dvec3 in_plane = p - glm::dot(p, n) * n;
  const double len = glm::length(in_plane);
  if (len > 1e-15) {
    const glm::dvec3 q = in_plane / len;
    // q lies between a and b when it is left of the plane through n and a, and right of the one through n, b.
    if (glm::dot(glm::cross(a, q), n) >= 0.0 && glm::dot(glm::cross(q, b), n) >= 0.0) return q;
  }
  return glm::dot(p, a) >= glm::dot(p, b) ? a : b;
}

// Non-adjacent edges closer than this (radians) count as crossing: a vertex on another edge is decided the
// same way after the directions are written and read back (renormalised, they move by a few ulps).
constexpr double kTouching = 1e-7;

// Whether non-adjacent minor arcs ab and cd (unit plane normals n_ab, n_cd) cross or come within kTouching
// of each other.
bool arcs_meet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& n_ab, const glm::dvec3& c,
               const glm::dvec3& d, const glm::dvec3& n_cd) {
  if (arcs_cross(a, b, c, d)) return true;
  for (const auto& [p, x, y, n] : {std::tuple{c, a, b, n_ab}, std::tuple{d, a, b, n_ab}, std::tuple{a, c, d, n_cd},
                                   std::tuple{b, c, d, n_cd}})
    if (angle_between(p, nearest_on_arc(p, x, y, n)) < kTouching) return true;
  return false;
}

}  // namespace

SphericalPolygon::SphericalPolygon(std::vector<glm::dvec3> vertices) : vertices_(std::move(vertices)) {
  const size_t n = vertices_.size();
  if (n < 3) throw InvalidArgument("a spherical polygon needs at least 3 directions, got " + std::to_string(n));
  for (size_t i = 0; i < n; ++i) {
    const double len = glm::length(vertices_[i]);
    if (!std::isfinite(len) || len < 1e-12)
      throw InvalidArgument("direction " + std::to_string(i) + " is " + (std::isfinite(len) ? "zero" : "not finite"));
    vertices_[i] /= len;
  }
  edge_normals_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = vertices_[i];
    const glm::dvec3& b = vertices_[(i + 1) % n];
    const glm::dvec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len < 1e-9)
      throw InvalidArgument("directions " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " are " +
                            (glm::dot(a, b) > 0 ? "equal" : "antipodal"));
    edge_normals_[i] = c / len;
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (arcs_meet(vertices_[i], vertices_[i + 1], edge_normals_[i], vertices_[j], vertices_[(j + 1) % n],
                    edge_normals_[j]))
        throw InvalidArgument("edges " + std::to_string(i) + " and " + std::to_string(j) +
                              " cross or touch: the polygon is not simple");
    }
  // A point just inside each edge's midpoint, closer to it than to any other edge, so it is known inside.
  inside_points_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 mid = glm::normalize(vertices_[i] + vertices_[(i + 1) % n]);
    double clearance = angle_between(vertices_[i], vertices_[(i + 1) % n]) / 2.0;
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const glm::dvec3 q = nearest_on_arc(mid, vertices_[j], vertices_[(j + 1) % n], edge_normals_[j]);
      clearance = std::min(clearance, angle_between(mid, q));
    }
    const double step = 0.25 * clearance;
    inside_points_[i] = std::cos(step) * mid + std::sin(step) * edge_normals_[i];
  }
}

glm::dvec3 SphericalPolygon::nearest_boundary_point(const glm::dvec3& direction) const {
  const size_t n = vertices_.size();
  glm::dvec3 best = vertices_[0];
  double best_dot = -2.0;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 q = nearest_on_arc(direction, vertices_[i], vertices_[(i + 1) % n], edge_normals_[i]);
    const double d = glm::dot(direction, q);
    if (d > best_dot) {
      best_dot = d;
      best = q;
    }
  }
  return best;
}

double SphericalPolygon::boundary_distance(const glm::dvec3& direction) const {
  return angle_between(glm::normalize(direction), nearest_boundary_point(glm::normalize(direction)));
}

bool SphericalPolygon::crosses_odd(const glm::dvec3& p) const {
  // Start from the known-inside point nearest p; if it is over 90 degrees away go through a waypoint so that
  // every leg is a well-defined minor arc.
  glm::dvec3 start = inside_points_[0];
  for (const glm::dvec3& r : inside_points_)
    if (glm::dot(r, p) > glm::dot(start, p)) start = r;
  glm::dvec3 legs[3] = {start, p, p};
  int leg_count = 1;
  if (glm::dot(start, p) < 0.0) {
    glm::dvec3 across = p - glm::dot(p, start) * start;
    if (glm::length(across) < 1e-6) across = glm::cross(start, std::abs(start.x) < 0.9 ? glm::dvec3(1, 0, 0)
                                                                                       : glm::dvec3(0, 1, 0));
    legs[1] = glm::normalize(across);
    leg_count = 2;
  }
  const size_t n = vertices_.size();
  bool odd = false;
  for (int l = 0; l < leg_count; ++l)
    for (size_t i = 0; i < n; ++i)
      if (arcs_cross(legs[l], legs[l + 1], vertices_[i], vertices_[(i + 1) % n])) odd = !odd;
  return odd;
}

bool SphericalPolygon::contains(const glm::dvec3& direction, double tolerance) const {
  const glm::dvec3 p = glm::normalize(direction);
  if (boundary_distance(p) <= tolerance) return true;
  return !crosses_odd(p);
}

}  // namespace cmocap
