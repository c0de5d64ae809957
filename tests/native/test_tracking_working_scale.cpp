// The working scale: frames larger than a contour's working size are tracked scaled down, with points
// converted between clip and working pixels (pixel centres aligned). Known answers: the sizes and factors,
// where a bright square lands in the scaled frame, and a textured disc tracked at half resolution in clip
// pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/motion.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "cmocap/tracking/working_scale.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

// A reddish textured disc of `radius` at `centre` on a yellowish textured background, anti-aliased rim.
cv::Mat disc_frame(cv::Size size, glm::dvec2 centre, double radius, const cv::Mat& background, const cv::Mat& skin,
                   glm::dvec2 texture_shift) {
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, texture_shift.x, 0, 1, texture_shift.y);
  cv::Mat moved;
  cv::warpAffine(skin, moved, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return tracking_scenes::paint_disc(background, moved, centre.x, centre.y, radius);
}

}  // namespace

TEST(WorkingScale, SizesFactorsAndPixelCentres) {
  const cmocap::WorkingScale hd = cmocap::working_scale({1920, 1080}, 960);
  EXPECT_EQ(hd.size, cv::Size(960, 540));
  EXPECT_EQ(hd.sx, 0.5);
  EXPECT_EQ(hd.sy, 0.5);
  // Working pixel 0 averages clip pixels 0 and 1: its centre is clip coordinate 0.5.
  EXPECT_EQ(hd.to_working({0.5, 0.5}), glm::dvec2(0.0, 0.0));
  EXPECT_EQ(hd.to_clip({959.0, 539.0}), glm::dvec2(1918.5, 1078.5));
  // Smaller frames, no working size: the clip's own pixels.
  EXPECT_TRUE(cmocap::working_scale({854, 480}, 960).identity());
  EXPECT_TRUE(cmocap::working_scale({3840, 2160}, 0).identity());
  // The rounded size sets each axis' factor; conversions are inverse to each other.
  const cmocap::WorkingScale odd = cmocap::working_scale({1001, 499}, 500);
  EXPECT_EQ(odd.size, cv::Size(500, 249));
  EXPECT_DOUBLE_EQ(odd.sx, 500.0 / 1001.0);
  EXPECT_DOUBLE_EQ(odd.sy, 249.0 / 499.0);
  const Points p{{-3.0, 7.25}, {1000.5, 498.0}, {123.4, 56.7}};
  const Points back = odd.to_clip(odd.to_working(p));
  for (size_t i = 0; i < p.size(); ++i) EXPECT_LT(glm::distance(back[i], p[i]), 1e-9);
}

TEST(WorkingScale, SmallClipsAreScaledUpToTheMinimumWorkingSize) {
  // Shorter than the minimum: scaled up to it (the longer side), never past the working size.
  const cmocap::WorkingScale small = cmocap::working_scale({214, 120}, 960, 854);
  EXPECT_EQ(small.size, cv::Size(854, 479));
  EXPECT_DOUBLE_EQ(small.sx, 854.0 / 214.0);
  EXPECT_DOUBLE_EQ(small.sy, 479.0 / 120.0);
  EXPECT_EQ(small.to_working({0.0, 0.0}), glm::dvec2(0.5 * 854.0 / 214.0 - 0.5, 0.5 * 479.0 / 120.0 - 0.5));
  EXPECT_EQ(cmocap::working_scale({160, 120}, 960, 640).size, cv::Size(640, 480));
  EXPECT_EQ(cmocap::working_scale({300, 200}, 500, 854).size, cv::Size(500, 333));
  EXPECT_EQ(cmocap::working_scale({120, 300}, 0, 600).size, cv::Size(240, 600));  // portrait; no working size
  // At or above the minimum, or without one: as before.
  EXPECT_TRUE(cmocap::working_scale({854, 480}, 960, 854).identity());
  EXPECT_TRUE(cmocap::working_scale({214, 120}, 960, 0).identity());
  EXPECT_EQ(cmocap::working_scale({1920, 1080}, 960, 854).size, cv::Size(960, 540));
}

TEST(WorkingScale, AScaledFrameShowsASquareWhereTheConversionPutsIt) {
  cv::Mat frame(400, 600, CV_8UC3, cv::Scalar(20, 20, 20));
  frame(cv::Rect(301, 121, 40, 60)).setTo(cv::Scalar(250, 250, 250));  // centre (320.5, 150.5) in clip px
  cmocap::InMemoryFrames provider(std::vector<cv::Mat>{frame});
  const cmocap::WorkingScale scale = cmocap::working_scale(frame.size(), 300);
  cmocap::SharedFrames shared(provider, scale);
  const cmocap::SharedFrame& f = shared.get(0);
  ASSERT_EQ(f.grey().size(), cv::Size(300, 200));
  ASSERT_EQ(f.bgr().size(), cv::Size(300, 200));
  const cv::Moments m = cv::moments(f.grey() > 128, true);
  const glm::dvec2 expected = scale.to_working({320.5, 150.5});
  EXPECT_NEAR(m.m10 / m.m00, expected.x, 0.01);
  EXPECT_NEAR(m.m01 / m.m00, expected.y, 0.01);
}

TEST(WorkingScale, ADiscTrackedAtHalfResolutionStaysOnItsBoundaryInClipPixels) {
  const cv::Size size(520, 440);
  const double radius = 100.0;
  const glm::dvec2 centre0(220.0, 200.0), velocity(3.0, 1.5);  // clip px per frame
  const cv::Mat background = tracking_scenes::texture(size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture(size, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  const int count = 8;
  for (int t = 0; t < count; ++t)
    frames.push_back(disc_frame(size, centre0 + velocity * static_cast<double>(t), radius, background, skin,
                                velocity * static_cast<double>(t)));
  cmocap::InMemoryFrames provider(frames);
  const Points start = tracking_scenes::circle(centre0, radius, 48);

  cmocap::TrackSettings s;
  s.working_size = 260;  // half of the clip's width
  s.segment_tolerance = 1.0;
  s.snake = false;
  const auto tracked = cmocap::track_range(provider, 0, count - 1, start, {}, true, s);
  ASSERT_EQ(tracked.size(), static_cast<size_t>(count));
  for (const auto& f : tracked) {
    const glm::dvec2 c = centre0 + velocity * static_cast<double>(f.frame);
    double worst = 0.0;
    for (const auto& p : f.points) worst = std::max(worst, std::abs(glm::distance(p, c) - radius));
    EXPECT_LT(worst, 1.0) << "frame " << f.frame;  // the half-resolution bound, 0.5 working px
    for (bool out : f.outside) EXPECT_FALSE(out);
  }
  EXPECT_EQ(tracked.front().points, start);  // the start contour comes back exactly

  // The frame tracker speaks clip pixels too: its points, and a correction set in them.
  cmocap::FrameTracker tracker(provider, 0, count - 1, {{start, true, s}});
  for (size_t i = 0; i < start.size(); ++i) EXPECT_LT(glm::distance(tracker.points(0)[i], start[i]), 1e-9);
  tracker.advance();
  const Points corrected = tracking_scenes::circle(centre0 + velocity, radius, 48);
  tracker.set_points(0, corrected);
  for (size_t i = 0; i < corrected.size(); ++i) EXPECT_LT(glm::distance(tracker.points(0)[i], corrected[i]), 1e-9);
}

TEST(WorkingScale, TheMotionOfAClipScaledUpIsPredictedOnItsOwnPixels) {
  // A textured disc moving (6, -4) px on a 160x120 clip. Scaled up 4x, the prediction works on the clip's own
  // pixels: the same points and global motion as the clip unscaled, converted (two ways to one result).
  const cv::Size size(160, 120);
  const auto centre = [](int t) { return glm::dvec2(70.0 + 6.0 * t, 60.0 - 4.0 * t); };
  cmocap::InMemoryFrames provider(tracking_scenes::moving_disc_frames(size, 30.0, centre, 2));
  const cmocap::WorkingScale up = cmocap::working_scale(size, 960, 640);
  ASSERT_DOUBLE_EQ(up.sx, 4.0);
  cmocap::SharedFrames own_frames(provider), up_frames(provider, up);
  cmocap::SharedFrame& own_a = own_frames.get(0);
  cmocap::SharedFrame& own_b = own_frames.get(1, 0);
  cmocap::SharedFrame& up_a = up_frames.get(0);
  cmocap::SharedFrame& up_b = up_frames.get(1, 0);
  EXPECT_EQ(up_a.grey().size(), cv::Size(640, 480));
  EXPECT_EQ(up_a.motion_grey().size(), size);
  EXPECT_TRUE(own_a.motion_scale().identity());

  const Points start = tracking_scenes::circle(centre(0), 30.0, 40);
  const cmocap::TrackSettings s;
  const cmocap::MotionEstimate own = cmocap::predict_motion(own_a, own_b, start, true, s);
  const cmocap::MotionEstimate scaled = cmocap::predict_motion(up_a, up_b, up.to_working(start), true, s);
  ASSERT_GT(own.tracked, 20);
  EXPECT_EQ(scaled.tracked, own.tracked);
  ASSERT_FALSE(scaled.global.empty());
  const Points expected = up.to_working(own.points), globally = up.to_working(cmocap::apply_motion(own.global, start));
  const Points moved = cmocap::apply_motion(scaled.global, up.to_working(start));
  for (size_t i = 0; i < start.size(); ++i) {
    EXPECT_LT(glm::distance(scaled.points[i], expected[i]), 1e-6) << "point " << i;
    EXPECT_LT(glm::distance(moved[i], globally[i]), 1e-6) << "point " << i;
    EXPECT_LT(glm::distance(own.points[i], start[i] + glm::dvec2(6.0, -4.0)), 0.5) << "point " << i;
  }
}

TEST(WorkingScale, ACorrectionIsGivenBackAsItWasGivenWhateverTheScale) {
  // Scaled by 0.7 (no power of two), points converted to working px and back are rounded: the frame tracker
  // gives a correction back as it was set until it steps on, then where it tracked to.
  const cv::Size size(320, 240);
  const auto centre = [](int t) { return glm::dvec2(150.0 + 3.0 * t, 120.0); };
  cmocap::InMemoryFrames provider(tracking_scenes::moving_disc_frames(size, 40.0, centre, 4));
  cmocap::TrackSettings s;
  s.working_size = 224;
  const Points start = tracking_scenes::circle(centre(0), 40.0, 30);
  cmocap::FrameTracker tracker(provider, 0, 3, {{start, true, s}});
  EXPECT_EQ(tracker.points(0), start);
  tracker.advance();
  const Points corrected = tracking_scenes::circle(centre(1) + glm::dvec2(0.1, 0.3), 40.0, 30);
  tracker.set_points(0, corrected);
  EXPECT_EQ(tracker.points(0), corrected);
  const Points there = tracker.advance()[0].points;
  EXPECT_EQ(tracker.points(0), there);
  for (const auto& p : there) EXPECT_LT(std::abs(glm::distance(p, centre(2)) - 40.0), 1.5);
}
