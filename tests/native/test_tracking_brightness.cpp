// Brightness changes with known answers: frames scaled by known gains (the estimate), and a textured disc
// moving over a background whose colours are the disc's made brighter, with the whole frame's gain changing
// from frame to frame or ramping (the tracking).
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

// A frame `gain` times as bright as `bgr`, clipped at 255 as a camera does.
cv::Mat scaled(const cv::Mat& bgr, double gain) {
  cv::Mat out;
  bgr.convertTo(out, CV_8U, gain);
  return out;
}

cv::Mat grey_of(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// Disc centre at frame k: 2 px a frame to the right, 1 px down.
glm::dvec2 centre(int k) { return {90.0 + 2.0 * k, 80.0 + 1.0 * k}; }

// The disc's texture (bluish grey) is the background's (the same hue, 1.35 times as bright) made darker: a
// frame brightened by about that much gives the disc the key's background colours.
cv::Mat frame(int k, double gain) {
  const cv::Mat background = tracking_scenes::texture(kSize, {108, 122, 135}, 12.0, 11);
  const cv::Mat skin = tracking_scenes::texture(kSize, {80, 90, 100}, 12.0, 12);
  return scaled(tracking_scenes::paint_moved_disc(background, skin, centre(0), centre(k), kRadius), gain);
}

double iou_with_disc(const Points& p, int k) {
  const cv::Rect all(0, 0, kSize.width, kSize.height);
  const cv::Mat region = cmocap::contour_region_mask(p, true, 0.0, all);
  cv::Mat truth = cv::Mat::zeros(kSize, CV_8U);
  cv::circle(truth, cv::Point(static_cast<int>(std::lround(centre(k).x)), static_cast<int>(std::lround(centre(k).y))),
             static_cast<int>(kRadius), 255, cv::FILLED);
  return static_cast<double>(cv::countNonZero(region & truth)) / cv::countNonZero(region | truth);
}

// The worst IoU with the truth over the tracked frames.
double worst_iou(const std::vector<double>& gains, bool follow) {
  std::vector<cv::Mat> frames;
  for (size_t k = 0; k < gains.size(); ++k) frames.push_back(frame(static_cast<int>(k), gains[k]));
  cmocap::InMemoryFrames source(frames);
  cmocap::TrackSettings s;
  s.follow_brightness = follow;
  const int last = static_cast<int>(gains.size()) - 1;
  const auto tracked = cmocap::track_range(source, 0, last, tracking_scenes::circle(centre(0), kRadius, 60), {}, true, s);
  double worst = 1.0;
  for (int k = 1; k <= last; ++k) worst = std::min(worst, iou_with_disc(tracked[static_cast<size_t>(k)].points, k));
  return worst;
}

}  // namespace

// The estimate as the tracker makes it: on both frames' coarse grey images.
double gain_between(const cv::Mat& from, const cv::Mat& to) {
  return cmocap::estimate_gain(cmocap::coarse_grey(grey_of(from)), cmocap::coarse_grey(grey_of(to)));
}

TEST(Brightness, GainOfAScaledFrameIsEstimatedWithin2Percent) {
  const cv::Mat image = tracking_scenes::texture(cv::Size(640, 360), {90, 110, 130}, 60.0, 5);
  for (const double gain : {0.7, 0.85, 1.0, 1.2, 1.3})
    EXPECT_NEAR(gain_between(image, scaled(image, gain)), gain, 0.02 * gain) << gain;
}

TEST(Brightness, GainIsEstimatedDespiteMotionAndClippedHighlights) {
  // Bright texture as smooth as a scene's at the coarse scale (a 640 px frame shrinks 4 times): at gain 1.3
  // its highlights clip (those pixels are skipped); the frame also moves 3.5 px right and 1.25 px down.
  const cv::Size size(640, 360);
  cv::Mat image;
  cv::GaussianBlur(tracking_scenes::texture(size, {170, 180, 190}, 140.0, 6), image, cv::Size(), 6.0);
  cv::Mat shifted;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 3.5, 0, 1, 1.25);
  cv::warpAffine(image, shifted, shift, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const cv::Mat brighter = scaled(shifted, 1.3);
  ASSERT_GT(cv::countNonZero(grey_of(brighter) == 255), 1000);  // some highlights are clipped
  EXPECT_NEAR(gain_between(image, brighter), 1.3, 0.02 * 1.3);
  EXPECT_NEAR(gain_between(brighter, image), 1.0 / 1.3, 0.02 / 1.3);
}

TEST(Brightness, FramesWithNothingUsableAreTakenAsEquallyBright) {
  const cv::Mat black(360, 640, CV_8UC3, cv::Scalar::all(5)), white(360, 640, CV_8UC3, cv::Scalar::all(255));
  EXPECT_EQ(gain_between(black, scaled(black, 1.3)), 1.0);
  EXPECT_EQ(gain_between(white, white), 1.0);
  EXPECT_EQ(cmocap::coarse_grey(grey_of(black)).cols, cmocap::kCoarseSide);
}

TEST(Brightness, NearSaturatedPixelsAreMarkedInFramesTooSmallToShrink) {
  // At most kCoarseSide px: kept as they are, but maybe-clipped pixels (>= 250) become 255 all the same.
  cv::Mat small(90, 120, CV_8U, cv::Scalar(100));
  small.at<uchar>(10, 20) = 252;
  small.at<uchar>(30, 40) = 249;
  const cv::Mat coarse = cmocap::coarse_grey(small);
  ASSERT_EQ(coarse.size(), small.size());
  EXPECT_EQ(coarse.at<uchar>(10, 20), 255);
  EXPECT_EQ(coarse.at<uchar>(30, 40), 249);
  EXPECT_EQ(coarse.at<uchar>(0, 0), 100);
}

TEST(Brightness, BadInputIsRejected) {
  const cv::Mat image = tracking_scenes::texture(kSize, {90, 110, 130}, 60.0, 5);
  EXPECT_THROW(cmocap::estimate_gain(image, grey_of(image)), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::coarse_grey(image), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::estimate_gain(grey_of(image), grey_of(image)(cv::Rect(0, 0, 10, 10))), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::gain_table(0.0), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::gain_table(std::nan("")), cmocap::InvalidArgument);
}

TEST(Brightness, ColoursOfABrighterFrameAreLookedUpAsInTheModelsFrame) {
  const cv::Mat image = frame(0, 1.0);
  const cmocap::ColourModel model = cmocap::learn_colour_model(image, tracking_scenes::circle(centre(0), kRadius, 60), 2.0, 4.0, 25.0);
  ASSERT_FALSE(model.empty());
  const cmocap::LogRatioTable plain(model, 3.0f);
  cmocap::LogRatioTable through_gain = plain;
  through_gain.set_gain(1.3);
  const cv::Mat brighter = scaled(image, 1.3);  // nothing clips: every value comes back exactly
  int changed_plain = 0;
  for (int y = 0; y < kSize.height; ++y)
    for (int x = 0; x < kSize.width; ++x) {
      const cv::Vec3b a = image.at<cv::Vec3b>(y, x), b = brighter.at<cv::Vec3b>(y, x);
      ASSERT_EQ(through_gain.at(b), plain.at(a));
      changed_plain += plain.at(b) != plain.at(a);
    }
  EXPECT_GT(changed_plain, kSize.area() / 2);  // without it most colours land in other cells
  // The skin, looked up plainly when 1.3 times as bright, looks like the key's surroundings.
  EXPECT_LT(plain.at(image.at<cv::Vec3b>(80, 90)), 0.0f);
  EXPECT_GT(plain.at(brighter.at<cv::Vec3b>(80, 90)), 0.0f);
}

TEST(Brightness, TrackingHoldsTheDiscThroughFlicker) {
  const std::vector<double> gains = {1.0, 1.3, 0.8, 1.25, 1.35, 0.85, 1.2, 1.3, 0.9, 1.35, 1.1, 1.3, 0.8, 1.35};
  const double followed = worst_iou(gains, true), ignored = worst_iou(gains, false);
  EXPECT_GT(followed, 0.9);
  EXPECT_LT(ignored, followed - 0.1);
}

TEST(Brightness, TrackingHoldsTheDiscThroughABrighteningRamp) {
  std::vector<double> gains;
  for (int k = 0; k < 16; ++k) gains.push_back(1.0 + 0.4 * k / 15.0);
  const double followed = worst_iou(gains, true), ignored = worst_iou(gains, false);
  EXPECT_GT(followed, 0.9);
  EXPECT_LT(ignored, followed - 0.1);
}
