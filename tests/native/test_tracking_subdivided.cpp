// Contours drawn with a few points (settings.max_spacing): tracked through points added between them, returned
// with their own, through every entry point (track_range with keys, FrameTracker, track_step).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kRadius = 50.0;

glm::dvec2 centre(int t) { return {110.0 + 1.5 * t, 100.0 + 0.75 * t}; }

// A textured disc translating over a textured background.
std::vector<cv::Mat> disc_frames(int count) {
  return tracking_scenes::moving_disc_frames(cv::Size(260, 220), kRadius, centre, count);
}

double worst_off_the_circle(const cmocap::TrackedFrame& f) {
  double worst = 0.0;
  for (const auto& p : f.points) worst = std::max(worst, std::abs(glm::distance(p, centre(f.frame)) - kRadius));
  return worst;
}

// In the scene's own pixels (max_spacing is in working px: scaled up, its contours would be subdivided more).
cmocap::TrackSettings with_spacing(double px) {
  cmocap::TrackSettings s;
  s.max_spacing = px;
  s.min_working_size = 0;
  return s;
}

void expect_same(const std::vector<cmocap::TrackedFrame>& a, const std::vector<cmocap::TrackedFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].confidence, b[f].confidence) << "frame " << a[f].frame;
    EXPECT_EQ(a[f].points, b[f].points) << "frame " << a[f].frame;
  }
}

}  // namespace

TEST(TrackingSubdivided, AContourOfEightPointsIsReturnedWithItsOwnOnTheBoundaryInEveryFrame) {
  // Eight points 38 px apart (their chords pass up to 3.8 px inside the disc), tracked with points every 6 px.
  cmocap::InMemoryFrames frames(disc_frames(10));
  const Points start = tracking_scenes::circle(centre(0), kRadius, 8);
  const auto tracked = cmocap::track_range(frames, 0, 9, start, {}, true, with_spacing(6.0));
  ASSERT_EQ(tracked.size(), 10u);
  EXPECT_EQ(tracked.front().points, start);
  for (const auto& f : tracked) {
    ASSERT_EQ(f.points.size(), 8u);
    ASSERT_EQ(f.outside.size(), 8u);
    EXPECT_LT(worst_off_the_circle(f), 1.0) << "frame " << f.frame;
    EXPECT_GT(f.confidence, 0.5) << "frame " << f.frame;
  }
  // The points between were tracked too: without them the result is another.
  const auto alone = cmocap::track_range(frames, 0, 9, start, {}, true, with_spacing(0.0));
  EXPECT_NE(alone.back().points, tracked.back().points);
}

TEST(TrackingSubdivided, AKeyWithOtherEdgeLengthsIsReturnedAsGiven) {
  // The key's points are unevenly spaced round the circle: its long edges need more pieces than the start's,
  // and both get them (one point count for the tracking).
  cmocap::InMemoryFrames frames(disc_frames(10));
  const Points start = tracking_scenes::circle(centre(0), kRadius, 8);
  Points key;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * (i + (i % 2 ? 0.3 : 0.0)) / 8.0;
    key.push_back(centre(9) + kRadius * glm::dvec2(std::cos(a), std::sin(a)));
  }
  const auto tracked = cmocap::track_range(frames, 0, 9, start, {{9, key}}, true, with_spacing(6.0));
  ASSERT_EQ(tracked.size(), 10u);
  EXPECT_EQ(tracked.back().points, key);
  for (const auto& f : tracked) {
    ASSERT_EQ(f.points.size(), 8u);
    EXPECT_LT(worst_off_the_circle(f), 1.5) << "frame " << f.frame;
  }
}

TEST(TrackingSubdivided, TheFrameTrackerAndOneStepTakeAndGiveTheContoursOwnPoints) {
  cmocap::InMemoryFrames frames(disc_frames(4));
  const Points start = tracking_scenes::circle(centre(0), kRadius, 8);
  cmocap::FrameTracker tracker(frames, 0, 3, {{start, true, with_spacing(6.0)}});
  const auto first = tracker.advance();
  ASSERT_EQ(first.front().points.size(), 8u);
  EXPECT_LT(worst_off_the_circle(first.front()), 1.0);
  EXPECT_EQ(tracker.points(0).size(), 8u);
  EXPECT_THROW(tracker.set_points(0, tracking_scenes::circle(centre(1), kRadius, 7)), cmocap::InvalidArgument);
  const Points corrected = tracking_scenes::circle(centre(1), kRadius, 8);
  tracker.set_points(0, corrected);
  EXPECT_EQ(tracker.points(0), corrected);
  EXPECT_LT(worst_off_the_circle(tracker.advance().front()), 1.0);

  const cmocap::TrackedFrame step = cmocap::track_step(frames, 2, 3, tracking_scenes::circle(centre(2), kRadius, 8),
                                                       tracking_scenes::circle(centre(1), kRadius, 8), true, with_spacing(6.0));
  ASSERT_EQ(step.points.size(), 8u);
  EXPECT_LT(worst_off_the_circle(step), 1.0);
  EXPECT_NE(step.points, cmocap::track_step(frames, 2, 3, tracking_scenes::circle(centre(2), kRadius, 8),
                                            tracking_scenes::circle(centre(1), kRadius, 8), true, with_spacing(0.0))
                             .points);
}

TEST(TrackingSubdivided, AContourAlreadyDenserThanTheSpacingIsTrackedExactlyAsWithoutIt) {
  // 48 points 6.5 px apart: a spacing of 8 adds none, so nothing may change.
  cmocap::InMemoryFrames frames(disc_frames(6));
  const Points start = tracking_scenes::circle(centre(0), kRadius, 48);
  expect_same(cmocap::track_range(frames, 0, 5, start, {}, true, with_spacing(8.0)),
              cmocap::track_range(frames, 0, 5, start, {}, true, with_spacing(0.0)));
}
