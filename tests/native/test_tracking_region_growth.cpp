// Region growth of a closed contour into clearly object-coloured neighbours (parts a key left out), with
// known answers: a textured ellipse with a thin "leg" that the start contour misses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/region_growth.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::dvec2 kCentre{120.0, 90.0};
constexpr double kRx = 60.0, kRy = 40.0;
// The leg: a 12 px wide bar from inside the body down to y = kLegBottom (50 px below the body).
const cv::Rect kLeg(150, 100, 12, 81);
constexpr double kLegBottom = 180.0;

Points ellipse(int n) {
  Points p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.emplace_back(kCentre.x + kRx * std::cos(a), kCentre.y + kRy * std::sin(a));
  }
  return p;
}

// A reddish textured body with a leg of `leg` texture on a yellowish textured background.
cv::Mat scene(cv::Scalar leg_colour) {
  const cv::Size size(260, 230);
  cv::Mat out = tracking_scenes::texture(size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture(size, {40, 70, 190}, 60.0, 2);
  const cv::Mat leg = tracking_scenes::texture(size, leg_colour, 60.0, 3);
  cv::Mat body = cv::Mat::zeros(size, CV_8U), bar = cv::Mat::zeros(size, CV_8U);
  cv::ellipse(body, cv::Point(120, 90), cv::Size(60, 40), 0.0, 0.0, 360.0, 255, cv::FILLED);
  bar(kLeg).setTo(255);
  leg.copyTo(out, bar);
  skin.copyTo(out, body);
  return out;
}

cmocap::TrackSettings reaching(double reach) {
  cmocap::TrackSettings s;
  s.grow_reach = reach;
  return s;
}

double lowest(const Points& p) {
  double y = -1e9;
  for (const auto& q : p) y = std::max(y, q.y);
  return y;
}

}  // namespace

TEST(RegionGrowth, RecoversALegTheContourMissedKeepingCountAndOrder) {
  const cv::Mat image = scene({40, 70, 190});  // the leg has the body's colours
  const Points start = ellipse(80);
  const cmocap::TrackSettings s = reaching(0.5);  // 0.5 x the 144 px diagonal: the whole 50 px leg
  const cmocap::Growth g = cmocap::grow_region(image, start, cmocap::learn_boundary_colours(image, start, s), s);
  ASSERT_EQ(g.points.size(), start.size());
  // The leg's area (12 x ~50 px) against the ellipse's (~7500 px).
  EXPECT_GT(g.grown, 0.05);
  EXPECT_LT(g.grown, 0.15);
  EXPECT_NEAR(lowest(g.points), kLegBottom, 2.5);
  // Points on the leg, and every point on the grown shape's outline (within 1.5 px of body or leg).
  int on_leg = 0;
  for (const auto& p : g.points) {
    if (p.y > kCentre.y + kRy + 3.0) {
      ++on_leg;
      EXPECT_GT(p.x, kLeg.x - 2.0);
      EXPECT_LT(p.x, kLeg.x + kLeg.width + 1.0);
    }
  }
  EXPECT_GE(on_leg, 6);
  // Order: same orientation, and walking the points goes once around the centre (the angle about the body's
  // centre turns by a full turn in total with no step back by more than a few degrees).
  EXPECT_GT(cmocap::signed_area(g.points) * cmocap::signed_area(start), 0.0);
  double turned = 0.0;
  for (size_t i = 0; i < g.points.size(); ++i) {
    const glm::dvec2 a = g.points[i] - kCentre, b = g.points[(i + 1) % g.points.size()] - kCentre;
    const double step = std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    EXPECT_GT(step, -0.1) << "point " << i << " steps back";
    turned += step;
  }
  EXPECT_NEAR(turned, 2.0 * kPi, 1e-6);
}

TEST(RegionGrowth, ReachesOnlyGrowReachBeyondTheContour) {
  const cv::Mat image = scene({40, 70, 190});
  const Points start = ellipse(80);
  const cmocap::TrackSettings s = reaching(0.1);  // 14.4 px of the 50 px leg
  const cmocap::Growth g = cmocap::grow_region(image, start, cmocap::learn_boundary_colours(image, start, s), s);
  // Some way down the leg (points are ~4 px apart, so the stub's bottom edge may fall between two), never
  // further than the reach.
  const double reach_line = kCentre.y + kRy + 0.1 * std::hypot(2.0 * kRx, 2.0 * kRy);
  EXPECT_GT(g.grown, 0.01);
  EXPECT_LE(lowest(g.points), reach_line + 1.0);
  EXPECT_GT(lowest(g.points), kCentre.y + kRy + 5.0);
}

// Growing from the ellipse on `image` changes nothing.
void expect_no_growth(const cv::Mat& image) {
  const Points start = ellipse(80);
  const cmocap::TrackSettings s = reaching(0.5);
  const cmocap::Growth g = cmocap::grow_region(image, start, cmocap::learn_boundary_colours(image, start, s), s);
  EXPECT_EQ(g.grown, 0.0);
  for (size_t i = 0; i < start.size(); ++i) EXPECT_EQ(g.points[i], start[i]);
}

TEST(RegionGrowth, DoesNotGrowIntoColoursThatAreNotTheObjects) {
  expect_no_growth(scene({60, 170, 60}));  // a green bar: neither the body's nor the background's colours
}

TEST(RegionGrowth, LeavesAContourOnItsWholeObjectAsItIs) {
  expect_no_growth(scene({170, 160, 60}));  // no leg: the bar is background
}

TEST(RegionGrowth, LeavesOutALookAlikeApartFromTheRegion) {
  // A patch of the body's colours within the reach, 8 px below the body (not touching it): not grown into.
  cv::Mat image = scene({170, 160, 60});
  const cv::Mat skin = tracking_scenes::texture(image.size(), {40, 70, 190}, 60.0, 4);
  const cv::Rect patch(100, 138, 40, 20);
  skin(patch).copyTo(image(patch));
  expect_no_growth(image);
}

TEST(RegionGrowth, TrackingFromAContourThatMissedTheLegFindsIt) {
  const cv::Mat image = scene({40, 70, 190});
  cmocap::InMemoryFrames frames({image, image, image});
  const Points start = ellipse(80);
  cmocap::TrackSettings s = reaching(0.5);
  const auto grown = cmocap::track_range(frames, 0, 2, start, {}, true, s);
  ASSERT_EQ(grown.size(), 3u);
  EXPECT_EQ(grown[0].points, start);  // the start contour is returned as given
  EXPECT_NEAR(lowest(grown[1].points), kLegBottom, 3.0);
  EXPECT_NEAR(lowest(grown[2].points), kLegBottom, 3.0);
  s.grow_reach = 0.0;
  const auto plain = cmocap::track_range(frames, 0, 2, start, {}, true, s);
  EXPECT_LT(lowest(plain[2].points), kCentre.y + kRy + 16.0);  // the 15 px search alone cannot reach the foot
}

TEST(RegionGrowth, ALargeBoxIsGrownDownscaledWithTheSameResult) {
  // The scene at 5x: the box exceeds segment_max_pixels and is worked on at about a third of the resolution.
  cv::Mat image;
  cv::resize(scene({40, 70, 190}), image, cv::Size(), 5.0, 5.0, cv::INTER_NEAREST);
  Points start = ellipse(80);
  for (auto& p : start) p = (p + 0.5) * 5.0 - 0.5;
  const cmocap::TrackSettings s = reaching(0.5);
  const cmocap::Growth g = cmocap::grow_region(image, start, cmocap::learn_boundary_colours(image, start, s), s);
  EXPECT_GT(g.grown, 0.05);
  EXPECT_LT(g.grown, 0.15);
  EXPECT_NEAR(lowest(g.points), (kLegBottom + 0.5) * 5.0 - 0.5, 5.0 * 2.5);
}

// Real footage (skipped without ../shared): on DAVIS horsejump-high frame 23 a fence post splits the horse's
// mask along a narrow slit, and spreading the points over what grew matched some of them across it, leaving a
// chord through the body (docs/benchmarks.md, session 6). Growth never leaves such a step.
TEST(RegionGrowth, NeverLeavesAChordAcrossTheRegion) {
  std::filesystem::path seq;
  for (std::filesystem::path d = CMOCAP_SOURCE_DIR; d.has_relative_path() && seq.empty(); d = d.parent_path())
    if (std::filesystem::is_directory(d / "shared" / "data" / "davis" / "horsejump-high"))
      seq = d / "shared" / "data" / "davis" / "horsejump-high";
  if (seq.empty()) GTEST_SKIP() << "../shared (DAVIS) is absent";
  const cv::Mat image = cv::imread((seq / "frames" / "00023.jpg").string());
  const cv::Mat mask = cv::imread((seq / "masks" / "00023.png").string(), cv::IMREAD_GRAYSCALE) > 0;
  std::vector<std::vector<cv::Point>> blobs;
  cv::findContours(mask, blobs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto& largest = *std::max_element(blobs.begin(), blobs.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  Points outline;
  for (const auto& p : largest) outline.emplace_back(p.x, p.y);
  const Points start = cmocap::resample_by_arc_length(outline, true, 200);
  const cmocap::TrackSettings s;
  const cmocap::Growth g = cmocap::grow_region(image, start, cmocap::learn_boundary_colours(image, start, s), s);
  const auto longest = [](const Points& p) {
    double d = 0.0;
    for (size_t i = 0; i < p.size(); ++i) d = std::max(d, glm::distance(p[i], p[(i + 1) % p.size()]));
    return d;
  };
  EXPECT_LE(longest(g.points), 3.0 * longest(start));
}
