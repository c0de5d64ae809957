// The colour fit of a tracked contour's confidence, on a disc of known colours: high on its boundary, none
// inside it, in the background or around background taken in, and what the tracker reports with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/confidence.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

const cv::Size kSize(200, 200);
const glm::dvec2 kCentre(100.0, 100.0);
constexpr double kRadius = 45.0;

cv::Mat background() { return tracking_scenes::texture(kSize, {170, 160, 60}, 40.0, 1); }

cv::Mat disc_frame() {
  return tracking_scenes::paint_disc(background(), tracking_scenes::texture(kSize, {40, 70, 190}, 60.0, 2), kCentre.x,
                                     kCentre.y, kRadius);
}

cmocap::LogRatioTable disc_colours(const cv::Mat& frame) {
  const cmocap::ColourModel model = cmocap::learn_colour_model(frame, tracking_scenes::circle(kCentre, kRadius, 64), 2.0, 4.0, 25.0);
  return cmocap::LogRatioTable(model, std::numeric_limits<float>::max());
}

}  // namespace

TEST(TrackingConfidence, ColourFitIsFullOnTheBoundaryWhicheverWayRound) {
  const cv::Mat frame = disc_frame();
  const cmocap::LogRatioTable colours = disc_colours(frame);
  Points boundary = tracking_scenes::circle(kCentre, kRadius, 64);
  const double fit = cmocap::colour_fit(frame, boundary, colours);
  EXPECT_GT(fit, 0.95);
  std::reverse(boundary.begin(), boundary.end());
  EXPECT_DOUBLE_EQ(cmocap::colour_fit(frame, boundary, colours), fit);
}

TEST(TrackingConfidence, ColourFitIsNoneWhereTheColoursDoNotChangeAcrossTheContour) {
  const cv::Mat frame = disc_frame();
  const cmocap::LogRatioTable colours = disc_colours(frame);
  // Inside the disc, in the background, and around the disc with a 10 px ring of background taken in.
  EXPECT_LT(cmocap::colour_fit(frame, tracking_scenes::circle(kCentre, 20.0, 48), colours), 0.05);
  EXPECT_LT(cmocap::colour_fit(frame, tracking_scenes::circle({25.0, 25.0}, 15.0, 48), colours), 0.05);
  EXPECT_LT(cmocap::colour_fit(frame, tracking_scenes::circle(kCentre, kRadius + 10.0, 64), colours), 0.05);
}

TEST(TrackingConfidence, ColourFitCountsThePartsThatFit) {
  const cv::Mat frame = disc_frame();
  const cmocap::LogRatioTable colours = disc_colours(frame);
  // Half on the boundary, half 10 px out in the background.
  Points half;
  for (const auto& p : tracking_scenes::circle(kCentre, 1.0, 64)) {
    const glm::dvec2 d = p - kCentre;
    half.push_back(kCentre + d * (d.y < 0.0 ? kRadius + 10.0 : kRadius));
  }
  EXPECT_NEAR(cmocap::colour_fit(frame, half, colours), 0.5, 0.1);
}

TEST(TrackingConfidence, ColourFitWithoutEvidenceIsNone) {
  const cv::Mat frame = disc_frame();
  EXPECT_EQ(cmocap::colour_fit(frame, tracking_scenes::circle(kCentre, kRadius, 64), cmocap::LogRatioTable()), 0.0);
  // Every sample off the frame.
  EXPECT_EQ(cmocap::colour_fit(frame, tracking_scenes::circle({-100.0, -100.0}, 20.0, 32), disc_colours(frame)), 0.0);
}

TEST(TrackingConfidence, AStepOntoAVanishedObjectIsFlagged) {
  // The disc stays where it is, or is gone from the next frame (only the background is left).
  const cv::Mat frame = disc_frame();
  const Points start = tracking_scenes::circle(kCentre, kRadius, 64);
  cmocap::InMemoryFrames stays({frame, frame}), vanishes({frame, background()});
  const cmocap::TrackSettings settings;
  const auto kept = cmocap::track_range(stays, 0, 1, start, {}, true, settings);
  const auto lost = cmocap::track_range(vanishes, 0, 1, start, {}, true, settings);
  EXPECT_GT(kept[1].confidence, 0.75);
  EXPECT_LT(lost[1].confidence, 0.35);
}

TEST(TrackingConfidence, AreaConsistencyFallsOutsideItsToleranceEitherWay) {
  EXPECT_DOUBLE_EQ(cmocap::area_consistency(500.0, 500.0), 1.0);
  EXPECT_DOUBLE_EQ(cmocap::area_consistency(500.0 * std::exp(0.1), 500.0), 1.0);  // within e^0.15
  EXPECT_NEAR(cmocap::area_consistency(500.0 * std::exp(0.65), 500.0), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(cmocap::area_consistency(500.0 / std::exp(0.65), 500.0), std::exp(-1.0), 1e-12);
  EXPECT_EQ(cmocap::area_consistency(0.0, 500.0), 0.0);
  EXPECT_EQ(cmocap::area_consistency(500.0, 0.0), 0.0);
}

namespace {

// Six frames of the disc growing from kRadius to 1.4 kRadius about its centre: its skin stretched with it (the
// camera closing in: LK sees the growth) or left as it is (a look-alike of its colours joining it: the motion
// does not grow the contour, the colours do). Returns the last frame's tracked result.
cmocap::TrackedFrame grown(bool skin_stretched) {
  const cv::Mat skin = tracking_scenes::texture(kSize, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  for (int t = 0; t <= 5; ++t) {
    const double s = 1.0 + 0.08 * t;
    cv::Mat painted = skin;  // shares skin's pixels: warped into a new image below, never in place
    if (skin_stretched) {
      const cv::Mat zoom = (cv::Mat_<double>(2, 3) << s, 0, (1 - s) * kCentre.x, 0, s, (1 - s) * kCentre.y);
      cv::Mat stretched;
      cv::warpAffine(skin, stretched, zoom, kSize, cv::INTER_LINEAR, cv::BORDER_REFLECT);
      painted = stretched;
    }
    frames.push_back(tracking_scenes::paint_disc(background(), painted, kCentre.x, kCentre.y, s * kRadius));
  }
  cmocap::InMemoryFrames provider(frames);
  return cmocap::track_range(provider, 0, 5, tracking_scenes::circle(kCentre, kRadius, 64), {}, true, {}).back();
}

}  // namespace

TEST(TrackingConfidence, ARegionGrownWhereItsMotionDidNotGrowItIsFlagged) {
  const cmocap::TrackedFrame zoomed = grown(true), joined = grown(false);
  // Both times the contour is on the grown disc, where the colours change all round.
  for (const auto* f : {&zoomed, &joined})
    for (const auto& p : f->points) EXPECT_LT(std::abs(glm::distance(p, kCentre) - 1.4 * kRadius), 2.0);
  EXPECT_GT(zoomed.confidence, 0.7);
  EXPECT_LT(joined.confidence, 0.75 * zoomed.confidence);
}
