// Putting a contour's points onto a boundary in order (assign_in_order).

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "cmocap/tracking/assign.hpp"

using cmocap::Points;

namespace {

// Distance from p to the closed polyline `loop`.
double distance_to(const Points& loop, glm::dvec2 p) {
  double best = INFINITY;
  for (size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
    best = std::min(best, glm::distance(p, a + t * (b - a)));
  }
  return best;
}

}  // namespace

TEST(TrackingAssign, PointsThatShareAPlaceLandOnTheBoundaryInOrder) {
  // A square's 16 points on its outline, points 2 and 3 on one spot (a step of 0 along the contour, at the
  // place whose window starts at the boundary's first sample): the assignment must neither point before its
  // chord table (UBSan caught that in a tracked disc) nor swap points.
  const Points square{{0, 0}, {40, 0}, {40, 40}, {0, 40}};
  Points predicted = cmocap::resample_by_arc_length(square, true, 16);
  predicted[3] = predicted[2];
  const Points out = cmocap::assign_in_order(predicted, square, 5.0, 1.0);
  ASSERT_EQ(out.size(), predicted.size());
  for (const auto& p : out) EXPECT_LT(distance_to(square, p), 1e-6);
  // In order: the places along the outline (perimeter 160) never step back by more than a few px.
  const auto place = [](glm::dvec2 p) {
    if (p.y <= 1e-6) return p.x;
    if (p.x >= 40 - 1e-6) return 40 + p.y;
    if (p.y >= 40 - 1e-6) return 120 - p.x;
    return 160 - p.y;
  };
  double travelled = 0.0;
  for (size_t i = 0; i < out.size(); ++i) {
    const double step = std::fmod(place(out[(i + 1) % out.size()]) - place(out[i]) + 160.0, 160.0);
    EXPECT_LT(step, 40.0) << "point " << i;
    travelled += step;
  }
  EXPECT_NEAR(travelled, 160.0, 1e-6);  // once round, not backwards
}
