// The reach-cone inside test against a brute-force one: the polygon's edges sampled densely, projected
// stereographically from a point known to be outside (the allowed region then maps to the bounded inside of a
// plane polygon), and a planar winding number.

#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/constants.hpp>
#include <glm/gtx/rotate_vector.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/rig/spherical_polygon.hpp"

using cmocap::SphericalPolygon;
using glm::dvec3;

namespace {

dvec3 from_angles(double polar_degrees, double azimuth_degrees) {
  const double p = glm::radians(polar_degrees), a = glm::radians(azimuth_degrees);
  return {std::sin(p) * std::cos(a), std::cos(p), std::sin(p) * std::sin(a)};  // polar angle from +Y
}

// Counter-clockwise seen from outside above +Y means decreasing azimuth in this parametrisation
// (x = cos, z = sin, looking down -Y).
std::vector<dvec3> ring(const std::vector<std::pair<double, double>>& polar_azimuth) {
  std::vector<dvec3> out;
  for (const auto& [p, a] : polar_azimuth) out.push_back(from_angles(p, a));
  return out;
}

struct BruteForce {
  std::vector<glm::dvec2> plane;  // sampled boundary, stereographic from `pole`
  std::vector<dvec3> samples;
  dvec3 pole;

  BruteForce(const std::vector<dvec3>& v, const dvec3& outside) : pole(glm::normalize(outside)) {
    for (size_t i = 0; i < v.size(); ++i) {
      const dvec3 a = glm::normalize(v[i]), b = glm::normalize(v[(i + 1) % v.size()]);
      const double angle = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
      const int steps = 400;
      for (int k = 0; k < steps; ++k) {  // slerp along the great circle
        const double t = angle * k / steps;
        const dvec3 p = (std::sin(angle - t) * a + std::sin(t) * b) / std::sin(angle);
        samples.push_back(p);
        plane.push_back(project(p));
      }
    }
  }

  glm::dvec2 project(const dvec3& p) const {
    const dvec3 u = glm::normalize(glm::cross(pole, std::abs(pole.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 w = glm::cross(pole, u);
    const double denom = 1.0 - glm::dot(p, pole);
    return {glm::dot(p, u) / denom, glm::dot(p, w) / denom};
  }

  int winding(const dvec3& p) const {
    const glm::dvec2 q = project(p);
    double total = 0.0;
    for (size_t i = 0; i < plane.size(); ++i) {
      const glm::dvec2 a = plane[i] - q, b = plane[(i + 1) % plane.size()] - q;
      total += std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    }
    return static_cast<int>(std::lround(total / (2.0 * glm::pi<double>())));
  }

  double distance(const dvec3& p) const {
    double best = 10.0;
    for (const dvec3& s : samples) best = std::min(best, std::acos(std::clamp(glm::dot(s, p), -1.0, 1.0)));
    return best;
  }
};

dvec3 random_direction(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(dvec3(n(rng), n(rng), n(rng)));
}

// Checks `contains` against the brute force on random directions away from the boundary; returns how many
// directions were inside so callers can check the test saw both kinds.
int compare_with_brute_force(const std::vector<dvec3>& vertices, const dvec3& outside_point, int count, unsigned seed) {
  const SphericalPolygon polygon(vertices);
  const BruteForce brute(vertices, outside_point);
  EXPECT_FALSE(polygon.contains(brute.pole)) << "the brute force needs a point outside";
  std::mt19937 rng(seed);
  int inside = 0, compared = 0;
  for (int i = 0; i < count; ++i) {
    const dvec3 p = random_direction(rng);
    if (brute.distance(p) < 0.02) continue;  // the sampled boundary is not exact there
    const bool expected = brute.winding(p) != 0;
    EXPECT_EQ(polygon.contains(p), expected) << "direction " << p.x << " " << p.y << " " << p.z;
    inside += expected;
    ++compared;
  }
  EXPECT_GT(compared, count / 2);
  return inside;
}

}  // namespace

TEST(SphericalPolygon, ConvexSquareAroundY) {
  const auto square = ring({{30, 45}, {30, -45}, {30, -135}, {30, -225}});
  const SphericalPolygon polygon(square);
  EXPECT_TRUE(polygon.contains({0, 1, 0}));
  EXPECT_FALSE(polygon.contains({0, -1, 0}));
  EXPECT_FALSE(polygon.contains({1, 0, 0}));
  const int inside = compare_with_brute_force(square, {0, -1, 0}, 600, 1);
  EXPECT_GT(inside, 10);
}

TEST(SphericalPolygon, ClockwiseListingAllowsTheComplement) {
  auto square = ring({{30, 45}, {30, -45}, {30, -135}, {30, -225}});
  std::reverse(square.begin(), square.end());
  const SphericalPolygon polygon(square);
  EXPECT_FALSE(polygon.contains({0, 1, 0}));
  EXPECT_TRUE(polygon.contains({0, -1, 0}));
  compare_with_brute_force(square, {0, 1, 0}, 600, 2);
}

TEST(SphericalPolygon, ConcaveStarAndLShape) {
  std::vector<std::pair<double, double>> star;
  for (int k = 0; k < 10; ++k) star.push_back({k % 2 ? 20.0 : 60.0, -36.0 * k});
  const int inside = compare_with_brute_force(ring(star), {0, -1, 0}, 800, 3);
  EXPECT_GT(inside, 20);
  // An L: a reflex vertex at (35, -90).
  const auto l_shape = ring({{10, 0}, {60, 0}, {60, -90}, {60, -180}, {35, -180}, {35, -90}});
  compare_with_brute_force(l_shape, {0, -1, 0}, 800, 4);
}

TEST(SphericalPolygon, LargerThanAHemisphere) {
  // A ring at 130 degrees from +Y: the allowed region is a cap of 130 degrees radius (about 82% of the sphere).
  std::vector<std::pair<double, double>> big;
  for (int k = 0; k < 7; ++k) big.push_back({130.0, -360.0 / 7 * k});
  const SphericalPolygon polygon(ring(big));
  EXPECT_TRUE(polygon.contains({1, 0, 0}));
  EXPECT_TRUE(polygon.contains({0, 0, -1}));
  EXPECT_FALSE(polygon.contains({0, -1, 0}));
  const int inside = compare_with_brute_force(ring(big), {0, -1, 0}, 800, 5);
  EXPECT_GT(inside, 500);
  // A concave one beyond a hemisphere: a wavy ring between 100 and 150 degrees.
  std::vector<std::pair<double, double>> wavy;
  for (int k = 0; k < 12; ++k) wavy.push_back({k % 2 ? 100.0 : 150.0, -30.0 * k});
  compare_with_brute_force(ring(wavy), {0, -1, 0}, 800, 6);
}

TEST(SphericalPolygon, RandomRotatedStarsAgreeWithBruteForce) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> radius(15, 150);
  for (int shape = 0; shape < 6; ++shape) {
    std::vector<std::pair<double, double>> pts;
    const int n = 5 + shape;
    for (int k = 0; k < n; ++k) pts.push_back({radius(rng), -360.0 * k / n});
    // Turn the whole polygon (and the outside point, the direction opposite its centre) somewhere random.
    const dvec3 axis = random_direction(rng);
    const double angle = 2.0 * shape + 0.5;
    std::vector<dvec3> v;
    for (const dvec3& p : ring(pts)) v.push_back(glm::rotate(p, angle, axis));
    compare_with_brute_force(v, glm::rotate(dvec3(0, -1, 0), angle, axis), 300, 100 + shape);
  }
}

TEST(SphericalPolygon, NearestBoundaryPointOfASymmetricCone) {
  // A regular 8-gon at 30 degrees around +Y; a direction at 60 degrees right in the middle of an edge's sector
  // projects onto that edge's midpoint, which lies on the great circle through +Y and the direction.
  std::vector<std::pair<double, double>> octagon;
  for (int k = 0; k < 8; ++k) octagon.push_back({30.0, -45.0 * k});
  const SphericalPolygon polygon(ring(octagon));
  const dvec3 outside = from_angles(60.0, -22.5);
  const dvec3 nearest = polygon.nearest_boundary_point(outside);
  const dvec3 mid = glm::normalize(from_angles(30, 0) + from_angles(30, -45));
  EXPECT_LT(glm::length(nearest - mid), 1e-12);
  EXPECT_NEAR(polygon.boundary_distance(outside), std::acos(glm::dot(outside, mid)), 1e-12);
  EXPECT_TRUE(polygon.contains(nearest));
  // Toward a vertex, the vertex itself is nearest.
  EXPECT_LT(glm::length(polygon.nearest_boundary_point(from_angles(80.0, -90.0)) - from_angles(30.0, -90.0)), 1e-12);
}

TEST(SphericalPolygon, RejectsDegeneratePolygons) {
  EXPECT_THROW(SphericalPolygon({{1, 0, 0}, {0, 1, 0}}), cmocap::InvalidArgument);
  EXPECT_THROW(SphericalPolygon({{1, 0, 0}, {0, 1, 0}, {0, std::nan(""), 1}}), cmocap::InvalidArgument);
  EXPECT_THROW(SphericalPolygon({{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}), cmocap::InvalidArgument);
  EXPECT_THROW(SphericalPolygon({{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}}), cmocap::InvalidArgument);
}

// A vertex exactly on a non-adjacent edge (found by the rig loader's fuzzer): before, it passed, and the same
// polygon written and read back (renormalised by a few ulps) was rejected as crossing.
TEST(SphericalPolygon, RejectsAVertexOnAnotherEdge) {
  const std::vector<glm::dvec3> touching{{0.6, 0.9, 0.3}, {0.3, 0.9, -0.3}, {-0.2, 0.9, 0.3}, {-0.3, 0.9, 0.3}};
  EXPECT_THROW(SphericalPolygon{touching}, cmocap::InvalidArgument);
  // Moved clear of the edge it is accepted, and stays accepted when renormalised.
  std::vector<glm::dvec3> clear = touching;
  clear[2] = {-0.2, 0.9, 0.2};
  const SphericalPolygon polygon(clear);
  EXPECT_NO_THROW(SphericalPolygon{polygon.vertices()});
}
