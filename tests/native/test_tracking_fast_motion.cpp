// Motion beyond the reach of LK from rest (a galloping animal, a clip tracked every few frames): the coarse
// match of the contour's inside (TrackSettings::coarse_match_reach) finds the shift LK then starts from.
#include <gtest/gtest.h>
#include <cmath>
#include <glm/geometric.hpp>
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

namespace {

constexpr double kRadius = 60.0;

// The disc's centre at frame t: 60 px a frame to the right for six frames, then back at the same speed, bobbing
// up and down; 60 px is beyond what LK's pyramid (3 levels, an 11 px window) reaches from rest.
glm::dvec2 galloping(int t) {
  const double x = t <= 6 ? 100.0 + 60.0 * t : 460.0 - 60.0 * (t - 6);
  return {x, 200.0 + 25.0 * std::sin(t)};
}

// The largest distance of any tracked point from the disc's outline, over every frame.
double worst_error(const std::vector<cmocap::TrackedFrame>& tracked, glm::dvec2 (*centre)(int)) {
  double worst = 0.0;
  for (const auto& f : tracked)
    for (const auto& p : f.points) worst = std::max(worst, std::abs(glm::distance(p, centre(f.frame)) - kRadius));
  return worst;
}

// A faintly textured brownish disc over faintly textured green ground (an animal over grass): once the
// contour is left behind, the boundary search and the growth do not find the disc again by its colours.
std::vector<cmocap::TrackedFrame> track(glm::dvec2 (*centre)(int), const cmocap::TrackSettings& settings) {
  const cv::Size size(960, 400);
  const cv::Mat ground = tracking_scenes::texture(size, {84, 124, 84}, 20.0, 1);
  const cv::Mat skin = tracking_scenes::texture(size, {78, 93, 143}, 20.0, 2);
  std::vector<cv::Mat> frames;
  for (int t = 0; t <= 10; ++t) frames.push_back(tracking_scenes::paint_moved_disc(ground, skin, centre(0), centre(t), kRadius));
  cmocap::InMemoryFrames provider(frames);
  return cmocap::track_range(provider, 0, 10, tracking_scenes::circle(centre(0), kRadius, 64), {}, true, settings);
}

}  // namespace

TEST(TrackingFastMotion, ADiscMovingSixtyPixelsAFrameBackAndForthIsHeld) {
  const auto tracked = track(galloping, {});
  ASSERT_EQ(tracked.size(), 11u);
  EXPECT_LT(worst_error(tracked, galloping), 1.0);
}

TEST(TrackingFastMotion, WithoutTheCoarseMatchTheSameDiscIsLost) {
  // The scene needs the match: LK from rest alone leaves the contour behind at the first step.
  cmocap::TrackSettings settings;
  settings.coarse_match_reach = 0;
  EXPECT_GT(worst_error(track(galloping, settings), galloping), 20.0);
}

TEST(TrackingFastMotion, WhereLkHoldsTheMatchChangesNothing) {
  // 8 px a frame: LK from rest checks back on nearly every corner, the match never runs, results bit for bit.
  const auto slow = [](int t) { return glm::dvec2(100.0 + 8.0 * t, 200.0 + 3.0 * std::sin(t)); };
  cmocap::TrackSettings without;
  without.coarse_match_reach = 0;
  const auto a = track(slow, {}), b = track(slow, without);
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) EXPECT_EQ(a[f].points, b[f].points) << "frame " << f;
  EXPECT_LT(worst_error(a, slow), 1.0);
}
