// Points added between a contour's own for tracking, and the contour's own picked back out.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "cmocap/contours/subdivide.hpp"

using cmocap::Points;

TEST(Subdivide, EdgesLongerThanTheSpacingAreCutIntoEqualPiecesAndTheGivenPointsStay) {
  // A closed 30 x 10 rectangle with spacing 8: the long sides in 4 pieces of 7.5, the short ones in 2 of 5.
  const Points rectangle{{0, 0}, {30, 0}, {30, 10}, {0, 10}};
  const cmocap::Subdivision sub = cmocap::subdivision_for({&rectangle}, true, 8.0);
  EXPECT_EQ(sub.pieces, (std::vector<int>{4, 2, 4, 2}));
  const Points dense = sub.apply(rectangle);
  ASSERT_EQ(dense.size(), sub.dense_size());
  ASSERT_EQ(dense.size(), 12u);
  EXPECT_EQ(dense[1], glm::dvec2(7.5, 0));
  EXPECT_EQ(dense[5], glm::dvec2(30, 5));
  for (size_t i = 0; i < dense.size(); ++i)
    EXPECT_LE(glm::distance(dense[i], dense[(i + 1) % dense.size()]), 8.0 + 1e-12);
  EXPECT_EQ(sub.pick(dense), rectangle);  // exactly, not approximately
}

TEST(Subdivide, AnOpenContourKeepsItsEndsAndItsVersionsShareOneCut) {
  // The key stretches the first edge to 20 px: both versions get its 3 pieces, so they keep one point count.
  const Points start{{0, 0}, {6, 0}, {12, 0}};
  const Points key{{0, 0}, {20, 0}, {26, 0}};
  const cmocap::Subdivision sub = cmocap::subdivision_for({&start, &key}, false, 8.0);
  EXPECT_EQ(sub.pieces, (std::vector<int>{3, 1}));
  EXPECT_EQ(sub.given_size(), 3u);
  const Points dense_start = sub.apply(start), dense_key = sub.apply(key);
  ASSERT_EQ(dense_start.size(), 5u);
  ASSERT_EQ(dense_key.size(), 5u);
  EXPECT_EQ(dense_key.front(), key.front());
  EXPECT_EQ(dense_key.back(), key.back());
  EXPECT_EQ(sub.pick(dense_key), key);
  EXPECT_EQ(sub.pick(std::vector<bool>{true, false, false, true, false}), (std::vector<bool>{true, true, false}));
}

TEST(Subdivide, NoSpacingOrShortEdgesCutNothing) {
  const Points triangle{{0, 0}, {5, 0}, {0, 5}};
  for (double spacing : {0.0, -1.0, 10.0}) {
    const cmocap::Subdivision sub = cmocap::subdivision_for({&triangle}, true, spacing);
    EXPECT_EQ(sub.pieces, (std::vector<int>{1, 1, 1})) << spacing;
    EXPECT_EQ(sub.apply(triangle), triangle);
  }
}

TEST(Subdivide, AFarFlungContourIsCutIntoNoMoreThanTheCap) {
  // 1e6 px edges at 1 px spacing would be millions of points: the spacing is widened to the cap instead.
  const Points huge{{0, 0}, {1e6, 0}, {1e6, 1e6}};
  const cmocap::Subdivision sub = cmocap::subdivision_for({&huge}, true, 1.0);
  EXPECT_LE(sub.dense_size(), cmocap::kMaxSubdividedPoints);
  EXPECT_GT(sub.dense_size(), cmocap::kMaxSubdividedPoints / 2);
  EXPECT_EQ(sub.pick(sub.apply(huge)), huge);
}
