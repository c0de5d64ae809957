// The colours either side of a contour against its key's: known answers on flat colour fields.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/side_colours.hpp"
#include "cmocap/tracking/tracker.hpp"

using cmocap::Points;

namespace {

// Left half `left`, right half `right` (BGR), split at x = 50 of a 100 x 100 image.
cv::Mat halves(cv::Scalar left, cv::Scalar right) {
  cv::Mat out(100, 100, CV_8UC3, right);
  out(cv::Rect(0, 0, 50, 100)).setTo(left);
  return out;
}

const Points kOnTheSplit = {{49.5, 20.0}, {49.5, 40.0}, {49.5, 60.0}, {49.5, 80.0}};

}  // namespace

TEST(SideColours, SameSidesAreSimilarOtherSurfacesAreNot) {
  const cv::Mat key = halves({30, 60, 150}, {120, 170, 190});
  const cmocap::SideColours at_key = cmocap::side_colours(key, kOnTheSplit, false);
  EXPECT_DOUBLE_EQ(cmocap::side_similarity(at_key, at_key), 1.0);
  // The same two surfaces, the contour moved along the split: as similar.
  Points along = kOnTheSplit;
  for (auto& p : along) p.y += 5.0;
  EXPECT_DOUBLE_EQ(cmocap::side_similarity(at_key, cmocap::side_colours(key, along, false)), 1.0);
  // Every channel 50 grey levels brighter on both sides: exp(-3 * 50^2 / (2 * 50^2)) = exp(-1.5).
  const cv::Mat brighter = halves({80, 110, 200}, {170, 220, 240});
  EXPECT_NEAR(cmocap::side_similarity(at_key, cmocap::side_colours(brighter, kOnTheSplit, false)), std::exp(-1.5), 1e-12);
  // Slipped onto an edge between other surfaces (white and green): nothing alike.
  const cv::Mat other = halves({240, 240, 240}, {40, 160, 40});
  EXPECT_LT(cmocap::side_similarity(at_key, cmocap::side_colours(other, kOnTheSplit, false)), 0.01);
  // One side the same (the object), the other changed behind it: half.
  const cv::Mat behind = halves({30, 60, 150}, {240, 240, 240});
  EXPECT_NEAR(cmocap::side_similarity(at_key, cmocap::side_colours(behind, kOnTheSplit, false)), 0.5, 0.01);
}

TEST(SideColours, SamplesOffTheFrameAndMismatchedContoursDoNotCompare) {
  const cv::Mat key = halves({30, 60, 150}, {120, 170, 190});
  // Points on the frame's left edge: their left side is off the frame, only the right side compares.
  const Points edge = {{0.0, 30.0}, {0.0, 70.0}};
  const cmocap::SideColours at_edge = cmocap::side_colours(key, edge, false);
  const bool left_off = at_edge.left[0].x < 0.0;
  EXPECT_TRUE(left_off || at_edge.right[0].x < 0.0);
  EXPECT_DOUBLE_EQ(cmocap::side_similarity(at_edge, at_edge), 1.0);
  EXPECT_EQ(cmocap::side_similarity(at_edge, cmocap::side_colours(key, kOnTheSplit, false)), 0.0);
}

TEST(SideColours, AnOpenContourOnAnEdgeBetweenOtherSurfacesHasLowerConfidence) {
  // The same edge in frame 1; in one clip it still separates the key's surfaces, in the other two new ones.
  const cv::Mat key = halves({30, 60, 150}, {120, 170, 190});
  cmocap::InMemoryFrames same({key, key});
  cmocap::InMemoryFrames other({key, halves({240, 240, 240}, {40, 160, 40})});
  const cmocap::TrackSettings s;
  const auto kept = cmocap::track_range(same, 0, 1, kOnTheSplit, {}, false, s);
  const auto slipped = cmocap::track_range(other, 0, 1, kOnTheSplit, {}, false, s);
  ASSERT_EQ(kept.size(), 2u);
  ASSERT_EQ(slipped.size(), 2u);
  EXPECT_GT(kept[1].confidence - slipped[1].confidence, 0.6);  // the sides' 0.7 of it, all but lost
}
