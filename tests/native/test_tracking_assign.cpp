// Putting a contour's points onto a boundary in order (assign_in_order).

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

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

namespace {

// The lowest k with the least sum of squares, every sum taken whole: what best_rotation must find.
long exhaustive_rotation(const Points& predicted, const Points& samples, const std::vector<long>& offsets) {
  const long m = static_cast<long>(samples.size());
  long best_k = 0;
  double best = INFINITY;
  for (long k = 0; k < m; ++k) {
    double cost = 0.0;
    for (size_t i = 0; i < predicted.size(); ++i) {
      const glm::dvec2 d = predicted[i] - samples[static_cast<size_t>((k + offsets[i]) % m)];
      cost += glm::dot(d, d);
    }
    if (cost < best) best = cost, best_k = k;
  }
  return best_k;
}

}  // namespace

TEST(TrackingAssign, TheBestRotationIsTheExhaustiveSearchsForSmallAndLargeContours) {
  // A wobbly loop's samples, and points on it starting a third of the way round, each moved by up to 2 px:
  // 60 points (every rotation summed in turn) and 1 500 (rotations visited in a subsample's order).
  for (const int n : {60, 1500}) {
    const long m = 4L * n;
    Points samples;
    for (long j = 0; j < m; ++j) {
      const double a = 2.0 * M_PI * static_cast<double>(j) / static_cast<double>(m);
      const double r = 80.0 + 10.0 * std::sin(3.0 * a) + 4.0 * std::cos(7.0 * a);
      samples.emplace_back(100.0 + r * std::cos(a), 100.0 + r * std::sin(a));
    }
    const long start = m / 3;
    Points predicted;
    std::vector<long> offsets;
    for (int i = 0; i < n; ++i) {
      offsets.push_back(4L * i + (i % 3 == 0 ? 1 : 0));  // uneven, as a bunched contour's places are
      const glm::dvec2 wobble(2.0 * std::sin(1.7 * i), 2.0 * std::cos(2.3 * i));
      predicted.push_back(samples[static_cast<size_t>((start + 4L * i) % m)] + wobble);
    }
    const long found = cmocap::best_rotation(predicted, samples, offsets);
    EXPECT_EQ(found, exhaustive_rotation(predicted, samples, offsets)) << n << " points";
    EXPECT_LE(std::abs(found - start), 2) << n << " points";
  }
  // Every rotation alike (each point as far from every sample): the lowest one, 0, in either regime.
  for (const int n : {60, 1500}) {
    const Points predicted(static_cast<size_t>(n), glm::dvec2(0.0, 0.0));
    Points samples;
    for (long j = 0; j < 4L * n; ++j) samples.push_back(j % 2 ? glm::dvec2(0.0, 1.0) : glm::dvec2(-1.0, 0.0));
    std::vector<long> offsets(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) offsets[static_cast<size_t>(i)] = 4L * i;
    EXPECT_EQ(cmocap::best_rotation(predicted, samples, offsets), 0) << n << " points";
  }
}
