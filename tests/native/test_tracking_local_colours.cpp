// The object's colours near each part of a contour (LocalColours) and what they change in the boundary search,
// with known answers: a brown body with a thin dark leg on sand, below a dark band (trees behind its back)
// that makes the leg's colour look like the surroundings' to the whole object's colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/colour_model.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

// The body spans x 60..220, y 60..140; the leg x 100..124, y 140..195 (wider than the search reaches: its far
// side is not in the evidence; docs/api.md, search_depth).
constexpr int kLegLeft = 100, kLegRight = 124, kLegTop = 140, kLegBottom = 195;

Points body_with_leg() {
  const Points corners{{60, 60}, {220, 60}, {220, 140}, {kLegRight, kLegTop}, {kLegRight, kLegBottom},
                       {kLegLeft, kLegBottom}, {kLegLeft, kLegTop}, {60, 140}};
  return cmocap::resample_by_arc_length(corners, true, 160);
}

cv::Mat scene() {
  const cv::Size size(280, 230);
  cv::Mat out = tracking_scenes::texture(size, {150, 175, 200}, 20.0, 1);  // sand
  const cv::Mat dark = tracking_scenes::texture(size, {40, 40, 45}, 15.0, 2);
  const cv::Mat brown = tracking_scenes::texture(size, {40, 70, 150}, 25.0, 3);
  cv::Mat trees = cv::Mat::zeros(size, CV_8U), body = cv::Mat::zeros(size, CV_8U), leg = cv::Mat::zeros(size, CV_8U);
  cv::rectangle(trees, cv::Rect(40, 36, 200, 14), 255, cv::FILLED);  // 10..24 px above the body's top
  cv::rectangle(body, cv::Rect(60, 60, 161, 81), 255, cv::FILLED);
  cv::rectangle(leg, cv::Rect(kLegLeft, kLegTop, kLegRight - kLegLeft + 1, kLegBottom - kLegTop + 1), 255, cv::FILLED);
  dark.copyTo(out, trees);
  brown.copyTo(out, body);
  dark.copyTo(out, leg);
  return out;
}

// The worst distance of the found points from their true places, over the lower part of the leg (the search
// moves points along their normals only).
double worst_on_lower_leg(const Points& found, const Points& truth) {
  double worst = 0.0;
  for (size_t i = 0; i < truth.size(); ++i)
    if (truth[i].y > kLegTop + 20) worst = std::max(worst, glm::distance(found[i], truth[i]));
  return worst;
}

}  // namespace

TEST(LocalColours, WindowsCoverThePointsInOrderAndHoldTheirPartsColours) {
  const cv::Mat image = scene();
  const Points truth = body_with_leg();
  const cmocap::ColourModel whole = cmocap::learn_colour_model(image, truth, 2.0, 4.0, 25.0);
  ASSERT_FALSE(whole.empty());
  const cmocap::LocalColours local = cmocap::learn_local_colours(image, truth, whole, 60.0, 30.0, 2.0, 4000.0);
  // About 590 px of outline in windows of about 60 px: 10 windows from point 0, in order.
  ASSERT_EQ(local.first.size(), 10u);
  ASSERT_EQ(local.log_inside.size(), 10u);
  EXPECT_EQ(local.first.front(), 0);
  EXPECT_TRUE(std::is_sorted(local.first.begin(), local.first.end()));
  // The leg's colour is far more likely in the window holding the leg's tip than in the whole inside.
  const size_t tip = static_cast<size_t>(
      std::min_element(truth.begin(), truth.end(), [](auto a, auto b) { return a.y > b.y; }) - truth.begin());
  const size_t w = static_cast<size_t>(std::upper_bound(local.first.begin(), local.first.end(), static_cast<int>(tip)) -
                                       local.first.begin() - 1);
  const cmocap::LogRatioTable whole_table(whole, 100.0f);
  const std::vector<float> log_outside = cmocap::log_probabilities(whole.outside);
  const cmocap::LogRatioTable leg_table(log_outside, local.log_inside[w], 100.0f);
  const cv::Vec3b leg_colour = image.at<cv::Vec3b>(kLegBottom - 5, (kLegLeft + kLegRight) / 2);
  EXPECT_GT(whole_table.at(leg_colour), 0.5f);                       // the whole object: surroundings-like
  EXPECT_LT(leg_table.at(leg_colour), whole_table.at(leg_colour) - 1.0f);  // its own part: far less so
  // A window far from the leg (point 0, the body's top-left corner) keeps the whole object's view of it.
  const cmocap::LogRatioTable far_table(log_outside, local.log_inside[0], 100.0f);
  EXPECT_GT(far_table.at(leg_colour), 0.0f);
}

TEST(LocalColours, TablesFromTheHalvesMatchTheModelsTable) {
  const cv::Mat image = scene();
  const cmocap::ColourModel whole = cmocap::learn_colour_model(image, body_with_leg(), 2.0, 4.0, 25.0);
  const cmocap::LogRatioTable direct(whole, 3.0f);
  const cmocap::LogRatioTable halves(cmocap::log_probabilities(whole.outside), cmocap::log_probabilities(whole.inside), 3.0f);
  for (const cv::Point p : {cv::Point(5, 5), cv::Point(100, 100), cv::Point(105, 180), cv::Point(120, 40)})
    EXPECT_NEAR(halves.at(image.at<cv::Vec3b>(p)), direct.at(image.at<cv::Vec3b>(p)), 1e-4f);
}

TEST(LocalColours, ContoursOffTheFrameOrWithoutAWholeModelHaveNone) {
  const cv::Mat image = scene();
  const cmocap::ColourModel whole = cmocap::learn_colour_model(image, body_with_leg(), 2.0, 4.0, 25.0);
  EXPECT_TRUE(cmocap::learn_local_colours(image, {{-90, -90}, {-40, -90}, {-60, -40}}, whole, 60.0, 30.0, 2.0, 4000.0).empty());
  EXPECT_TRUE(cmocap::learn_local_colours(image, body_with_leg(), cmocap::ColourModel{}, 60.0, 30.0, 2.0, 4000.0).empty());
}

// The search from a prediction 2 px off: with the whole object's colours the dark leg looks like the dark band
// of surroundings and is cut off; with its own part's colours it stays on the leg's outline.
TEST(LocalColours, TheBoundarySearchKeepsAThinPartOfRareColour) {
  const cv::Mat image = scene();
  const Points truth = body_with_leg();
  cmocap::TrackSettings s;
  const cmocap::ColourModel model = cmocap::learn_boundary_colours(image, truth, s);
  const cmocap::LocalColours local = cmocap::learn_boundary_local_colours(image, truth, model);
  ASSERT_FALSE(local.empty());
  Points predicted = truth;
  for (auto& p : predicted) p += glm::dvec2(2.0, 1.0);
  const cmocap::BoundarySearch whole = cmocap::search_boundary(image, predicted, model, s);
  const cmocap::BoundarySearch parts = cmocap::search_boundary(image, predicted, model, s, 1.0, &local);
  ASSERT_TRUE(whole.ok);
  ASSERT_TRUE(parts.ok);
  EXPECT_GT(worst_on_lower_leg(whole.points, truth), 6.0);  // the scene is a real test: cut off
  EXPECT_LT(worst_on_lower_leg(parts.points, truth), 3.0);  // the prediction was 2.2 px off
  // Local colours for another number of points are not used (the search falls back to the whole object's).
  const cmocap::LocalColours other = cmocap::learn_boundary_local_colours(image, cmocap::resample_by_arc_length(truth, true, 40), model);
  const cmocap::BoundarySearch mismatched = cmocap::search_boundary(image, predicted, model, s, 1.0, &other);
  EXPECT_EQ(mismatched.points, whole.points);
}

// Tracked through a clip of the scene moving 3 px right per frame: the leg's lower part stays on the leg with
// the default settings and is cut off without local colours.
TEST(LocalColours, TrackingHoldsOnToTheLegWhereTheWholeObjectsColoursLoseIt) {
  const cv::Mat still = scene();
  std::vector<cv::Mat> frames;
  for (int t = 0; t < 6; ++t) {
    cv::Mat moved;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 3.0 * t, 0, 1, 0);
    cv::warpAffine(still, moved, shift, still.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    frames.push_back(moved);
  }
  cmocap::InMemoryFrames clip(frames);
  const Points truth = body_with_leg();
  const auto worst_at_end = [&](bool local) {
    cmocap::TrackSettings s;
    s.local_colours = local;
    s.min_working_size = 0;  // the scene's own pixels, which its leg and bands were drawn for (not scaled up 5x)
    const auto tracked = cmocap::track_range(clip, 0, 5, truth, {}, true, s);
    Points expected = truth;
    for (auto& p : expected) p.x += 15.0;
    return worst_on_lower_leg(tracked.back().points, expected);
  };
  EXPECT_LT(worst_at_end(true), 3.0);
  EXPECT_GT(worst_at_end(false), 6.0);
}
