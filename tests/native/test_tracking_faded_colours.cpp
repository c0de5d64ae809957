// Faded colours (chroma_stretch) with known answers: the factor from the pixels' chroma, the stretch of one
// colour, the table's cells against the stretched image's, and a disc whose colour differs from the ground's
// only within one 16-level cell per channel, found by the boundary search only when its colours are stretched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/settings.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kRadius = 50.0;
const glm::dvec2 kCentre(100.0, 100.0);

// Bluish ground (BGR 125, 120, 115) and a reddish disc (115, 120, 125) of equal grey, both with a grey texture
// of +-6 levels: every pixel of both falls into the cells (7, 7, 7) and its neighbours alike.
cv::Mat faded_disc() {
  const cv::Size size(200, 200);
  cv::Mat shade = tracking_scenes::texture(size, {128, 128, 128}, 6.0, 1), grey;
  cv::cvtColor(shade, grey, cv::COLOR_BGR2GRAY);
  cv::Mat ground(size, CV_8UC3), disc(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const int d = grey.at<uchar>(y, x) - 128;
      ground.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(125 + d), cv::saturate_cast<uchar>(120 + d),
                                             cv::saturate_cast<uchar>(115 + d));
      disc.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(115 + d), cv::saturate_cast<uchar>(120 + d),
                                           cv::saturate_cast<uchar>(125 + d));
    }
  return tracking_scenes::paint_disc(ground, disc, kCentre.x, kCentre.y, kRadius);
}

double mean_radial_error(const Points& points) {
  double sum = 0.0;
  for (const auto& p : points) sum += std::abs(glm::distance(p, kCentre) - kRadius);
  return sum / static_cast<double>(points.size());
}

}  // namespace

TEST(FadedColours, TheStretchBringsThreeInFourPixelsChromaUpTo30Levels) {
  // Chroma 10 (B 100, G 105, R 110) everywhere: 3x.
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat(20, 20, CV_8UC3, cv::Scalar(100, 105, 110))), 3.0);
  // A quarter of the pixels strongly coloured does not count: the 75th percentile is the faded rest's.
  cv::Mat mixed(20, 20, CV_8UC3, cv::Scalar(100, 105, 110));
  mixed.rowRange(0, 5).setTo(cv::Scalar(20, 90, 200));
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(mixed), 3.0);
  mixed.rowRange(0, 6).setTo(cv::Scalar(20, 90, 200));
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(mixed), 1.0);
  // Coloured footage is left as it is; grey and nearly grey at most 8x; nothing to measure: 1.
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat(8, 8, CV_8UC3, cv::Scalar(40, 70, 150))), 1.0);
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat(8, 8, CV_8UC3, cv::Scalar(30, 45, 60))), 1.0);
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat(8, 8, CV_8UC3, cv::Scalar(90, 90, 90))), 8.0);
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat(8, 8, CV_8UC3, cv::Scalar(90, 91, 92))), 8.0);
  EXPECT_DOUBLE_EQ(cmocap::chroma_stretch(cv::Mat()), 1.0);
}

TEST(FadedColours, AColourIsPutFurtherFromItsGreyAndClamped) {
  uchar out[3];
  const uchar a[3] = {100, 110, 120};  // grey 110
  cmocap::stretch_colour(a, out, 2.0f);
  EXPECT_EQ(cv::Vec3b(out[0], out[1], out[2]), cv::Vec3b(90, 110, 130));
  cmocap::stretch_colour(a, out, 1.0f);
  EXPECT_EQ(cv::Vec3b(out[0], out[1], out[2]), cv::Vec3b(100, 110, 120));
  const uchar b[3] = {0, 128, 255};  // grey 127.67: -127.7, 128.3, 382.3
  cmocap::stretch_colour(b, out, 2.0f);
  EXPECT_EQ(cv::Vec3b(out[0], out[1], out[2]), cv::Vec3b(0, 128, 255));
  const uchar c[3] = {77, 77, 77};  // grey stays grey
  cmocap::stretch_colour(c, out, 8.0f);
  EXPECT_EQ(cv::Vec3b(out[0], out[1], out[2]), cv::Vec3b(77, 77, 77));
}

TEST(FadedColours, TheTablesCellsAreTheStretchedImagesBins) {
  // Two ways: the table's lookup of each pixel, and the bins of the image stretched beforehand.
  cv::Mat image(32, 32, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  const int n = cmocap::LogRatioTable::kBins * cmocap::LogRatioTable::kBins * cmocap::LogRatioTable::kBins;
  std::vector<float> a(static_cast<size_t>(n)), b(static_cast<size_t>(n), 0.0f);
  for (int k = 0; k < n; ++k) a[static_cast<size_t>(k)] = static_cast<float>(k);  // the table's value is its cell
  for (const double stretch : {1.0, 2.5, 8.0}) {
    const cmocap::LogRatioTable table(a, b, std::numeric_limits<float>::max(), stretch);
    const cv::Mat s = cmocap::stretched(image, stretch);
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b v = s.at<cv::Vec3b>(y, x);
        const int cell = (v[0] >> 4) * 256 + (v[1] >> 4) * 16 + (v[2] >> 4);
        ASSERT_EQ(table.at(image.at<cv::Vec3b>(y, x)), static_cast<float>(cell)) << stretch << " at " << x << ", " << y;
      }
  }
}

TEST(FadedColours, TheBoundarySearchFindsAFadedDiscOnlyWithItsColoursStretched) {
  const cv::Mat image = faded_disc();
  const Points truth = tracking_scenes::circle(kCentre, kRadius, 64);
  Points predicted = truth;
  for (auto& p : predicted) p = kCentre + 0.84 * (p - kCentre) + glm::dvec2(4.0, -3.0);  // 8 px in, shifted
  ASSERT_GT(mean_radial_error(predicted), 6.0);
  cmocap::TrackSettings s;
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, truth, s);
  EXPECT_GT(model.stretch, 2.0);
  const cmocap::BoundarySearch found = cmocap::search_boundary(image, predicted, model, s);
  ASSERT_TRUE(found.ok);
  EXPECT_LT(mean_radial_error(found.points), 1.5);
  // The colours as they are: object and ground share their cells, and the search has nothing to go on.
  s.stretch_colours = false;
  const cmocap::ColourModel plain = cmocap::learn_boundary_colours(image, truth, s);
  EXPECT_EQ(plain.stretch, 1.0);
  const cmocap::BoundarySearch lost = cmocap::search_boundary(image, predicted, plain, s);
  EXPECT_GT(mean_radial_error(lost.points), 4.0);
}
