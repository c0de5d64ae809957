// Contours: validation, arc-length resampling, and new versions in other frames (paper 4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "cmocap/contours/contour.hpp"
#include "cmocap/contours/propagate.hpp"
#include "cmocap/core/errors.hpp"

using cmocap::Points;

TEST(Contours, ValidationRejectsTooFewAndNonFinitePoints) {
  EXPECT_THROW(cmocap::validate_contour({{0, 0}}, false), cmocap::InvalidArgument);
  EXPECT_NO_THROW(cmocap::validate_contour({{0, 0}, {1, 0}}, false));
  EXPECT_THROW(cmocap::validate_contour({{0, 0}, {1, 0}}, true), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::validate_contour({{0, 0}, {1, std::nan("")}, {2, 2}}, true), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::validate_contour({{0, 0}, {std::numeric_limits<double>::infinity(), 0}}, false),
               cmocap::InvalidArgument);
}

TEST(Contours, ResamplingASquareGivesEvenSpacingOnItsSides) {
  const Points square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Points r = cmocap::resample_by_arc_length(square, true, 8);
  ASSERT_EQ(r.size(), 8u);
  const Points expected{{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}, {5, 10}, {0, 10}, {0, 5}};
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r[i].x, expected[i].x, 1e-9);
    EXPECT_NEAR(r[i].y, expected[i].y, 1e-9);
  }
  const Points open = cmocap::resample_by_arc_length({{0, 0}, {9, 0}}, false, 4);
  EXPECT_NEAR(open[1].x, 3.0, 1e-12);
  EXPECT_NEAR(open[3].x, 9.0, 1e-12);
  EXPECT_THROW(cmocap::resample_by_arc_length(square, true, 2), cmocap::InvalidArgument);
  EXPECT_NEAR(cmocap::arc_length(square, true), 40.0, 1e-12);
  EXPECT_NEAR(cmocap::arc_length(square, false), 30.0, 1e-12);
}

TEST(Contours, ExtrapolationAndInterpolationAreExactOnLinearMotion) {
  // Each point moves at its own constant velocity: p(t) = p0 + v t.
  const Points p0{{1, 2}, {5, -3}, {8, 8}};
  const Points v{{0.5, -1.25}, {2, 0}, {-3, 1.5}};
  auto at = [&](int t) {
    Points p(p0.size());
    for (size_t i = 0; i < p.size(); ++i) p[i] = p0[i] + v[i] * static_cast<double>(t);
    return p;
  };
  const Points ex = cmocap::extrapolate_contour(at(3), 3, at(4), 4, 7);
  const Points back = cmocap::extrapolate_contour(at(4), 4, at(3), 3, -2);
  const Points in = cmocap::interpolate_contour(at(10), 10, at(2), 2, 5);
  for (size_t i = 0; i < p0.size(); ++i) {
    EXPECT_NEAR(ex[i].x, at(7)[i].x, 1e-12);
    EXPECT_NEAR(ex[i].y, at(7)[i].y, 1e-12);
    EXPECT_NEAR(back[i].x, at(-2)[i].x, 1e-12);
    EXPECT_NEAR(in[i].x, at(5)[i].x, 1e-12);
    EXPECT_NEAR(in[i].y, at(5)[i].y, 1e-12);
  }
  EXPECT_THROW(cmocap::interpolate_contour(at(0), 0, at(2), 2, 3), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::extrapolate_contour(at(0), 1, at(2), 1, 3), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::interpolate_contour(at(0), 0, Points{{0, 0}, {1, 1}}, 2, 1), cmocap::InvalidArgument);
}

TEST(Contours, BoundingBoxIsTheExtremeCoordinates) {
  const cmocap::Bounds b = cmocap::bounding_box({{3.0, -1.0}, {-2.5, 4.0}, {1.0, 7.5}});
  EXPECT_EQ(b.lo, glm::dvec2(-2.5, -1.0));
  EXPECT_EQ(b.hi, glm::dvec2(3.0, 7.5));
  const cmocap::Bounds none = cmocap::bounding_box({});
  EXPECT_EQ(none.lo, glm::dvec2(0.0));
  EXPECT_EQ(none.hi, glm::dvec2(0.0));
}

TEST(Contours, ResamplingAtSharesOfTheLengthRoundTripsWithArcShares) {
  const Points open{{0, 0}, {10, 0}, {10, 30}};  // length 40
  const std::vector<double> shares = cmocap::arc_shares(open, false);
  ASSERT_EQ(shares.size(), 3u);
  EXPECT_DOUBLE_EQ(shares[1], 0.25);
  EXPECT_DOUBLE_EQ(shares[2], 1.0);
  const Points at = cmocap::resample_at(open, false, {0.0, 0.125, 0.5, 1.0});
  EXPECT_EQ(at[1], glm::dvec2(5, 0));
  EXPECT_EQ(at[2], glm::dvec2(10, 10));
  EXPECT_EQ(at[3], glm::dvec2(10, 30));
  // A closed square (perimeter 40): shares from its first point round, never 1.
  const Points square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<double> round = cmocap::arc_shares(square, true);
  EXPECT_DOUBLE_EQ(round[3], 0.75);
  const Points back = cmocap::resample_at(square, true, round);
  for (size_t i = 0; i < square.size(); ++i) EXPECT_LT(glm::distance(back[i], square[i]), 1e-12);
  EXPECT_EQ(cmocap::resample_at(square, true, {0.875})[0], glm::dvec2(0, 5));
  EXPECT_THROW(cmocap::resample_at({{0, 0}}, false, {0.5}), cmocap::InvalidArgument);
}
