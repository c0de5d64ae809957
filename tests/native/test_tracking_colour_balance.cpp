// Colour balance changes (auto white balance) with known answers: frames with each channel scaled by a known
// gain (the per-channel estimate, the lookup through those gains), and a textured disc moving over a ground
// whose colour is the disc's warmed up, with the white balance drifting warmer over the clip (the tracking).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/core/errors.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/regions.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

const cv::Size kSize(240, 180);
constexpr double kRadius = 40.0;

// `bgr` with each channel scaled by its gain, clipped at 255 as a camera does.
cv::Mat cast(const cv::Mat& bgr, const cmocap::Gains& g) {
  cv::Mat out;
  cv::multiply(bgr, cv::Scalar(g.b, g.g, g.r), out, 1.0, CV_8U);
  return out;
}

glm::dvec2 centre(int k) { return {90.0 + 2.0 * k, 80.0 + 1.0 * k}; }

// The disc (BGR 100, 110, 90) warmed up by blue x 0.8 and red x 1.28 has the ground's colour (80, 110, 115),
// at about the same grey: a brightness gain cannot undo it, a gain per channel can.
cv::Mat frame(int k, const cmocap::Gains& g) {
  const cv::Mat ground = tracking_scenes::texture(kSize, {80, 110, 115}, 12.0, 21);
  const cv::Mat skin = tracking_scenes::texture(kSize, {100, 110, 90}, 12.0, 22);
  return cast(tracking_scenes::paint_moved_disc(ground, skin, centre(0), centre(k), kRadius), g);
}

double iou_with_disc(const Points& p, int k) {
  const cv::Mat region = cmocap::contour_region_mask(p, true, 0.0, cv::Rect(0, 0, kSize.width, kSize.height));
  cv::Mat truth = cv::Mat::zeros(kSize, CV_8U);
  cv::circle(truth, cv::Point(static_cast<int>(std::lround(centre(k).x)), static_cast<int>(std::lround(centre(k).y))),
             static_cast<int>(kRadius), 255, cv::FILLED);
  return static_cast<double>(cv::countNonZero(region & truth)) / cv::countNonZero(region | truth);
}

}  // namespace

TEST(ColourBalance, EachChannelsGainIsEstimatedWithin2Percent) {
  const cv::Mat image = tracking_scenes::texture(cv::Size(640, 360), {90, 110, 130}, 60.0, 5);
  const cmocap::Gains g(0.8, 1.05, 1.25);
  const cmocap::Gains found = cmocap::estimate_gains(cmocap::coarse_colour(image), cmocap::coarse_colour(cast(image, g)));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(found[c], g[c], 0.02 * g[c]) << c;
  // One channel of the coarse image is the coarse image of that channel.
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  cv::Mat red;
  cv::extractChannel(cmocap::coarse_colour(image), red, 2);
  EXPECT_EQ(cv::norm(red, cmocap::coarse_grey(channels[2]), cv::NORM_INF), 0.0);
}

TEST(ColourBalance, ColoursOfACastFrameAreLookedUpAsInTheModelsFrame) {
  const cv::Mat image = frame(0, {});
  const cmocap::ColourModel model = cmocap::learn_colour_model(image, tracking_scenes::circle(centre(0), kRadius, 60), 2.0, 4.0, 25.0);
  ASSERT_FALSE(model.empty());
  const cmocap::LogRatioTable plain(model, 3.0f);
  cmocap::LogRatioTable through = plain;
  const cmocap::Gains g(0.8, 1.0, 1.25);  // 0.8 x 5 / 4 = 1: every value of these channels comes back exactly
  through.set_gain(g);
  const cv::Mat warmer = cast(image, g);
  int changed = 0;
  for (int y = 0; y < kSize.height; ++y)
    for (int x = 0; x < kSize.width; ++x) {
      const cv::Vec3b a = image.at<cv::Vec3b>(y, x), b = warmer.at<cv::Vec3b>(y, x);
      if (a[2] * 1.25 > 255.0) continue;  // clipped: its true value is lost
      ASSERT_EQ(through.at(b), plain.at(a)) << x << ", " << y;
      changed += plain.at(b) != plain.at(a);
    }
  EXPECT_GT(changed, kSize.area() / 2);
  // The undone image is the image, two ways.
  EXPECT_LE(cv::norm(cmocap::undo_gain(warmer, g), image, cv::NORM_INF), 1.0);
}

TEST(ColourBalance, TrackingHoldsTheDiscWhileTheWhiteBalanceDrifts) {
  std::vector<cv::Mat> frames;
  const int last = 14;
  for (int k = 0; k <= last; ++k) {
    const double s = static_cast<double>(k) / last;
    frames.push_back(frame(k, {1.0 - 0.2 * s, 1.0, 1.0 + 0.28 * s}));
  }
  cmocap::InMemoryFrames source(frames);
  double worst[2] = {1.0, 1.0};
  for (const bool follow : {true, false}) {
    cmocap::TrackSettings s;
    s.follow_brightness = follow;
    const auto tracked = cmocap::track_range(source, 0, last, tracking_scenes::circle(centre(0), kRadius, 60), {}, true, s);
    for (int k = 1; k <= last; ++k)
      worst[follow ? 0 : 1] = std::min(worst[follow ? 0 : 1], iou_with_disc(tracked[static_cast<size_t>(k)].points, k));
  }
  EXPECT_GT(worst[0], 0.9);
  EXPECT_LT(worst[1], worst[0] - 0.1);
}

TEST(ColourBalance, BadInputIsRejected) {
  const cv::Mat image = tracking_scenes::texture(kSize, {90, 110, 130}, 60.0, 5);
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  EXPECT_THROW(cmocap::coarse_colour(grey), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::estimate_gains(grey, grey), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::estimate_gains(image, image(cv::Rect(0, 0, 10, 10))), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::undo_gain(image, cmocap::Gains(1.0, 0.0, 1.0)), cmocap::InvalidArgument);
}
