// The boundary search that refines closed contours (colour histograms, edges, dynamic programming along the
// contour) and its pieces, with known answers: a textured disc on a differently coloured textured background.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::dvec2 kCentre{120.0, 110.0};
constexpr double kRadius = 55.0;

Points ellipse(glm::dvec2 c, double rx, double ry, int n) {
  Points p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.emplace_back(c.x + rx * std::cos(a), c.y + ry * std::sin(a));
  }
  return p;
}

// A reddish textured disc of kRadius at kCentre on a yellowish textured background.
cv::Mat disc_image(glm::dvec2 centre = kCentre) {
  cv::Mat out = tracking_scenes::texture({240, 220}, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture({240, 220}, {40, 70, 190}, 60.0, 2);
  cv::Mat mask = cv::Mat::zeros(out.size(), CV_8U);
  cv::circle(mask, cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)), static_cast<int>(kRadius), 255,
             cv::FILLED);
  skin.copyTo(out, mask);
  return out;
}

double worst_radial_error(const Points& points, glm::dvec2 centre) {
  double worst = 0.0;
  for (const auto& p : points) worst = std::max(worst, std::abs(glm::distance(p, centre) - kRadius));
  return worst;
}

}  // namespace

TEST(ColourModel, LogRatioIsNegativeOnTheObjectAndPositiveAround) {
  const cv::Mat image = disc_image();
  const cmocap::ColourModel model =
      cmocap::learn_colour_model(image, ellipse(kCentre, kRadius, kRadius, 64), 2.0, 4.0, 25.0);
  ASSERT_FALSE(model.empty());
  EXPECT_NEAR(cv::sum(model.inside)[0], 1.0, 1e-4);
  EXPECT_NEAR(cv::sum(model.outside)[0], 1.0, 1e-4);
  const cv::Mat ratio = cmocap::outside_log_ratio(model, image);
  ASSERT_EQ(ratio.size(), image.size());
  EXPECT_LT(ratio.at<float>(110, 120), -1.0f);  // disc centre
  EXPECT_GT(ratio.at<float>(10, 10), 1.0f);     // background corner
  // Blending the outside towards another model's moves it by the weight.
  const cmocap::ColourModel other =
      cmocap::learn_colour_model(image, ellipse(kCentre, 20.0, 20.0, 32), 2.0, 4.0, 10.0);
  const cmocap::ColourModel half = cmocap::blend_outside(model, other.outside, 0.5);
  EXPECT_LT(cv::norm(half.outside, 0.5 * (model.outside + other.outside), cv::NORM_INF), 1e-6);
  EXPECT_EQ(cv::norm(half.inside, model.inside, cv::NORM_INF), 0.0);
}

// Rings of four flat colours around a disc of radius 40: the band 6..24 px outside the contour (radii 46..64)
// holds the third colour only, the inside the first; at a quarter resolution (a 4x larger scene) the same.
TEST(ColourModel, TheOutsideBandIsTheRingsAtThoseDistances) {
  for (const int scale : {1, 4}) {
    const int size = 200 * scale;
    const cv::Point c(size / 2, size / 2);
    cv::Mat image(size, size, CV_8UC3, cv::Scalar(250, 250, 250));                            // beyond 70
    cv::circle(image, c, 70 * scale, cv::Scalar(30, 200, 30), cv::FILLED);                    // 46..70
    cv::circle(image, c, 46 * scale, cv::Scalar(200, 30, 30), cv::FILLED);                    // 40..46
    cv::circle(image, c, 40 * scale, cv::Scalar(30, 30, 200), cv::FILLED);                    // the disc
    const Points contour = ellipse({size / 2.0, size / 2.0}, 40.0 * scale, 40.0 * scale, 90);
    const cmocap::ColourModel model = cmocap::learn_colour_model(image, contour, 2.0 * scale, 6.0 * scale, 24.0 * scale);
    ASSERT_FALSE(model.empty());
    const auto share = [](const cv::Mat& hist, cv::Vec3b bgr) { return hist.at<float>(bgr[0] >> 4, bgr[1] >> 4, bgr[2] >> 4); };
    EXPECT_GT(share(model.inside, {30, 30, 200}), 0.99f) << "scale " << scale;
    EXPECT_GT(share(model.outside, {30, 200, 30}), 0.97f) << "scale " << scale;
    // The surroundings alone are the same histogram.
    const cv::Mat outside = cmocap::learn_surroundings(image, contour, 6.0 * scale, 24.0 * scale);
    EXPECT_EQ(cv::norm(outside, model.outside, cv::NORM_INF), 0.0);
  }
}

TEST(ColourModel, TooSmallAContourGivesAnEmptyModel) {
  const cv::Mat image = disc_image();
  EXPECT_TRUE(cmocap::learn_colour_model(image, ellipse(kCentre, 1.0, 1.0, 8), 2.0, 4.0, 25.0).empty());
}

TEST(BoundarySearch, PullsAShiftedAndMisshapenPredictionOntoTheDisc) {
  const cv::Mat image = disc_image();
  cmocap::TrackSettings s;
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, ellipse(kCentre, kRadius, kRadius, 80), s);
  // The prediction is 6 px off to the right and squashed by 8 px vertically.
  const Points predicted = ellipse(kCentre + glm::dvec2(6.0, 0.0), kRadius, kRadius - 8.0, 80);
  ASSERT_GT(worst_radial_error(predicted, kCentre), 8.0);
  const cmocap::BoundarySearch r = cmocap::search_boundary(image, predicted, model, s);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.points.size(), predicted.size());
  EXPECT_LT(worst_radial_error(r.points, kCentre), 1.5);
  EXPECT_GT(r.agreement, 0.7);
  EXPECT_LE(r.agreement, 1.0);
}

TEST(BoundarySearch, AContourOfMorePointsThanOpenCVsRemapTakesAtOnceIsSearchedWhole) {
  // cv::remap takes maps of fewer than 32 767 rows, and the search samples a row per point: a mask's outline
  // of a 4K frame can have more. 33 000 points 3 px inside the disc come out on its edge.
  const cv::Mat image = disc_image();
  cmocap::TrackSettings s;
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, ellipse(kCentre, kRadius, kRadius, 80), s);
  const Points predicted = ellipse(kCentre, kRadius - 3.0, kRadius - 3.0, 33000);
  const cmocap::BoundarySearch r = cmocap::search_boundary(image, predicted, model, s);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.points.size(), predicted.size());
  EXPECT_LT(worst_radial_error(r.points, kCentre), 1.5);
}

TEST(BoundarySearch, KeepsACorrectPredictionWithinTheSegmentTolerance) {
  const cv::Mat image = disc_image();
  cmocap::TrackSettings s;
  s.segment_tolerance = 1.0;
  const Points exact = ellipse(kCentre, kRadius - 0.5, kRadius - 0.5, 60);  // on the rim's pixel centres
  const cmocap::BoundarySearch r =
      cmocap::search_boundary(image, exact, cmocap::learn_boundary_colours(image, exact, s), s);
  ASSERT_TRUE(r.ok);
  for (size_t i = 0; i < exact.size(); ++i) EXPECT_LT(glm::distance(r.points[i], exact[i]), 0.5) << "point " << i;
}

TEST(BoundarySearch, WithoutAColourModelKeepsThePrediction) {
  const cv::Mat image = disc_image();
  const Points predicted = ellipse(kCentre, 40.0, 40.0, 30);
  const cmocap::BoundarySearch r = cmocap::search_boundary(image, predicted, cmocap::ColourModel{}, cmocap::TrackSettings{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.points, predicted);
}

TEST(UntangleContour, RemovesALoopAndKeepsThePointsOnTheOutline) {
  // A 40 px square (20 points), one point carried across its neighbours (a loop through the outside).
  Points square;
  for (int i = 0; i < 5; ++i) square.emplace_back(20.0 + 10.0 * i, 20.0);
  for (int i = 0; i < 5; ++i) square.emplace_back(70.0, 20.0 + 10.0 * i);
  for (int i = 0; i < 5; ++i) square.emplace_back(70.0 - 10.0 * i, 70.0);
  for (int i = 0; i < 5; ++i) square.emplace_back(20.0, 70.0 - 10.0 * i);
  Points looped = square;
  std::swap(looped[2], looped[3]);  // the edge 1-2-3-4 now doubles back: a self-intersection
  looped[2].y -= 6.0, looped[3].y -= 6.0;
  const Points out = cmocap::untangle_contour(looped, 5.0, 1.0);
  ASSERT_EQ(out.size(), looped.size());
  // Every point on the outline of what the looped polygon encloses (part of its own edges).
  for (const auto& p : out) {
    double to_outline = 1e9;
    for (size_t i = 0; i < looped.size(); ++i) {
      const glm::dvec2 a = looped[i], b = looped[(i + 1) % looped.size()];
      const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      to_outline = std::min(to_outline, glm::distance(p, a + t * (b - a)));
    }
    EXPECT_LT(to_outline, 1.5) << p.x << ", " << p.y;
  }
  // In order along the outline: the polygon has the square's area (give or take the raster and the bump).
  EXPECT_NEAR(std::abs(cmocap::signed_area(out)), 50.0 * 50.0, 0.12 * 2500.0);
}

TEST(BoundarySearch, APredictionPartlyOffTheFrameStaysFiniteAndKeepsItsPointsOutside) {
  const cv::Mat image = disc_image();
  cmocap::TrackSettings s;
  const Points key = ellipse(kCentre, kRadius, kRadius, 60);
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, key, s);
  // Shifted so that a third of it is left of the frame: no crash, finite points, some still outside.
  const Points predicted = ellipse({30.0, 110.0}, kRadius, kRadius, 60);
  const cmocap::BoundarySearch r = cmocap::search_boundary(image, predicted, model, s);
  ASSERT_EQ(r.points.size(), predicted.size());
  int outside = 0;
  for (const auto& p : r.points) {
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    outside += p.x < -0.5;
  }
  EXPECT_GT(outside, 5);
}

TEST(BoundarySearch, OnAFlatImageThePredictionStays) {
  // No colour difference and no edges: nothing to move towards.
  const cv::Mat flat(200, 200, CV_8UC3, cv::Scalar(90, 120, 150));
  cmocap::TrackSettings s;
  const Points predicted = ellipse({100.0, 100.0}, 50.0, 40.0, 40);
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(flat, predicted, s);
  const cmocap::BoundarySearch r = cmocap::search_boundary(flat, predicted, model, s);
  ASSERT_TRUE(r.ok);
  for (size_t i = 0; i < predicted.size(); ++i) EXPECT_LT(glm::distance(r.points[i], predicted[i]), 1e-9);
  EXPECT_EQ(r.agreement, 0.0);
}

namespace {

// The disc with a thin leg (8 px wide, 45 px long) hanging below it, the leg in a grey the colour model has
// seen neither inside nor outside (no evidence either way, like white socks against light sand); its exact
// outline (pixel centres of the boundary, evenly resampled) and the image.
struct LeggedDisc {
  cv::Mat image;
  Points outline;
  cv::Rect leg;
};

LeggedDisc legged_disc() {
  LeggedDisc out{disc_image(), {}, cv::Rect(static_cast<int>(kCentre.x) - 4, static_cast<int>(kCentre.y) + 45, 8, 45)};
  out.image(out.leg).setTo(cv::Scalar(128, 128, 128));
  cv::Mat mask = cv::Mat::zeros(out.image.size(), CV_8U);
  cv::circle(mask, cv::Point(static_cast<int>(kCentre.x), static_cast<int>(kCentre.y)), static_cast<int>(kRadius), 255,
             cv::FILLED);
  mask(out.leg).setTo(255);
  std::vector<std::vector<cv::Point>> blobs;
  cv::findContours(mask, blobs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Points boundary;
  for (const auto& p : blobs.at(0)) boundary.emplace_back(p.x, p.y);
  out.outline = cmocap::resample_by_arc_length(boundary, true, 160);
  return out;
}

}  // namespace

TEST(BoundarySearch, KeepsAThinPartWhoseFarSideLooksLikeTheSurroundings) {
  const LeggedDisc scene = legged_disc();
  cmocap::TrackSettings s;
  EXPECT_EQ(s.search_depth, 12.0);  // the default, tried below after 8 px
  s.search_depth = 8.0;
  // Colours from the disc alone: the leg's grey is unseen, neither object nor surroundings.
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(scene.image, ellipse(kCentre, kRadius, kRadius, 80), s);
  const double leg_end = scene.leg.y + scene.leg.height - 1;
  const auto lowest = [](const Points& p) {
    return std::max_element(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.y < b.y; })->y;
  };
  ASSERT_NEAR(lowest(scene.outline), leg_end, 0.5);
  const cmocap::BoundarySearch r = cmocap::search_boundary(scene.image, scene.outline, model, s);
  ASSERT_TRUE(r.ok);
  // The evidence stops at the leg's far side and 8 px beyond the prediction: most of the leg stays (its
  // neutral tip gives a little), the disc's points stay within 1.5 px.
  EXPECT_GT(lowest(r.points), leg_end - 14.0);
  for (size_t i = 0; i < r.points.size(); ++i) {
    if (scene.outline[i].y < scene.leg.y - 5) {
      EXPECT_LT(glm::distance(r.points[i], scene.outline[i]), 1.5) << "point " << i;
    }
  }
  // With the default depth the leg stays too.
  s.search_depth = cmocap::TrackSettings().search_depth;
  EXPECT_GT(lowest(cmocap::search_boundary(scene.image, scene.outline, model, s).points), leg_end - 14.0);
  // Reading the whole range (search_depth 0, the earlier search), the surroundings beyond the leg cut half of
  // it off.
  s.search_depth = 0.0;
  EXPECT_LT(lowest(cmocap::search_boundary(scene.image, scene.outline, model, s).points), leg_end - 18.0);
}

TEST(BoundarySearch, APredictionJustOffTheFrameKeepsTheFirstPassWhenTheShorterPassesCannotSearch) {
  // The disc's right edge 12 px left of the frame: the first pass (+-15 px) reads the frame's first columns,
  // the refine passes (+-5 px) would read none. Their failure leaves the first pass's result, not a failed
  // search (which would drop the refinement altogether).
  const cv::Mat image = disc_image();
  cmocap::TrackSettings s;
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, ellipse(kCentre, kRadius, kRadius, 60), s);
  const Points predicted = ellipse({-32.0, 110.0}, 20.0, 20.0, 40);
  const cmocap::BoundarySearch r = cmocap::search_boundary(image, predicted, model, s);
  EXPECT_TRUE(r.ok);
  ASSERT_EQ(r.points.size(), predicted.size());
  for (const auto& p : r.points) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}
