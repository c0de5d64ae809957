// A key drawn the other way round is put back in the contour's direction before tracking (directed_like):
// otherwise tracking from the start to it point by point crosses every point over.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/contours/contour.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/key_direction.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The radius of a lopsided blob (no symmetry a turn could match) in direction a.
double blob_radius(double a) { return 45.0 + 10.0 * std::cos(a) + 6.0 * std::sin(2.0 * a); }

// n points of the blob's outline about c, from direction 0 on, the way the angle runs (clockwise on screen).
Points blob(glm::dvec2 c, int n) {
  Points p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.emplace_back(c.x + blob_radius(a) * std::cos(a), c.y + blob_radius(a) * std::sin(a));
  }
  return p;
}

// How far p lies from the blob's outline about c, along the ray from c (px).
double off_outline(glm::dvec2 p, glm::dvec2 c) {
  const glm::dvec2 d = p - c;
  return std::abs(glm::length(d) - blob_radius(std::atan2(d.y, d.x)));
}

// The textured blob moving 2 px right and 1 down per frame over a textured background.
std::vector<cv::Mat> blob_frames(int count, glm::dvec2 (*centre)(int)) {
  const cv::Size size(240, 200);
  const cv::Mat background = tracking_scenes::texture(size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture(size, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < count; ++t) {
    const glm::dvec2 c = centre(t);
    std::vector<cv::Point> outline;
    for (const auto& p : blob(c, 720)) outline.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    cv::Mat mask = cv::Mat::zeros(size, CV_8U);
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, 255);
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, c.x - centre(0).x, 0, 1, c.y - centre(0).y);
    cv::Mat moved, frame = background.clone();
    cv::warpAffine(skin, moved, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    moved.copyTo(frame, mask);
    frames.push_back(frame);
  }
  return frames;
}

glm::dvec2 blob_centre(int t) { return {100.0 + 2.0 * t, 95.0 + 1.0 * t}; }

}  // namespace

TEST(KeyDirection, AClosedKeyDrawnTheOtherWayIsTrackedToAsIfDrawnTheContoursWay) {
  const int last = 8, n = 60;
  cmocap::InMemoryFrames frames(blob_frames(last + 1, blob_centre));
  const Points start = blob(blob_centre(0), n);
  // The key at the last frame drawn anew: the other way round, from a point a third of the way round.
  Points key = blob(blob_centre(last), n);
  std::reverse(key.begin(), key.end());
  std::rotate(key.begin(), key.begin() + n / 3, key.end());
  const auto tracked = cmocap::track_range(frames, 0, last, start, {{last, key}}, true, cmocap::TrackSettings{});
  ASSERT_EQ(tracked.size(), static_cast<size_t>(last + 1));
  for (const auto& f : tracked) {
    double worst = 0.0;
    for (const auto& p : f.points) worst = std::max(worst, off_outline(p, blob_centre(f.frame)));
    EXPECT_LT(worst, 2.0) << "frame " << f.frame;
    EXPECT_GT(cmocap::signed_area(f.points), 0.0) << "frame " << f.frame;  // the start's way round
  }
  // The key comes back with its own points, numbered from the one at the start's first point's place.
  const Points& at_key = tracked.back().points;
  const Points truth = blob(blob_centre(last), n);
  for (int i = 0; i < n; ++i) EXPECT_LT(glm::distance(at_key[static_cast<size_t>(i)], truth[static_cast<size_t>(i)]), 1e-9) << i;
}

TEST(KeyDirection, AKeyDrawnAnewFromAnotherStartKeepsEveryPointOnItsOwnPartOfTheOutline) {
  const int last = 8, n = 60;
  cmocap::InMemoryFrames frames(blob_frames(last + 1, blob_centre));
  // The key drawn the contour's way round but from a point a third of the way round: tracked as given,
  // every point would slide a third of the way round the outline between the start and the key.
  Points key = blob(blob_centre(last), n);
  std::rotate(key.begin(), key.begin() + n / 3, key.end());
  const auto tracked = cmocap::track_range(frames, 0, last, blob(blob_centre(0), n), {{last, key}}, true, cmocap::TrackSettings{});
  ASSERT_EQ(tracked.size(), static_cast<size_t>(last + 1));
  for (const auto& f : tracked) {
    const Points truth = blob(blob_centre(f.frame), n);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, glm::distance(f.points[static_cast<size_t>(i)], truth[static_cast<size_t>(i)]));
    EXPECT_LT(worst, 3.0) << "frame " << f.frame;
  }
}

TEST(KeyDirection, AnOpenKeyDrawnTheOtherWayIsNumberedFromItsLastPoint) {
  const Points reference{{10, 10}, {20, 12}, {30, 15}, {40, 20}};
  const Points moved_back{{48, 33}, {38, 28}, {28, 25}, {18, 23}};  // the same piece 8 px on, drawn backwards
  const Points out = cmocap::directed_like(moved_back, reference, false);
  ASSERT_EQ(out.size(), moved_back.size());
  for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], moved_back[moved_back.size() - 1 - i]);
  // Turned by 90 degrees (a leg swinging between keys) it runs the same way: left as it is.
  const Points turned{{30, 0}, {28, 10}, {25, 20}, {20, 30}};
  EXPECT_EQ(cmocap::directed_like(turned, reference, false), turned);
}

TEST(KeyDirection, AKeyDrawnFromAnotherStartIsNumberedFromThePointThatFitsTheContoursFirst) {
  const Points reference = blob({100, 95}, 48);
  const Points moved = blob({110, 100}, 48);  // the blob 10 px on, numbered as the contour
  // Drawn anew from a point a third of the way round: numbered as the contour again (its points kept).
  Points redrawn = moved;
  std::rotate(redrawn.begin(), redrawn.begin() + 16, redrawn.end());
  EXPECT_EQ(cmocap::directed_like(redrawn, reference, true), moved);
  // Points slid a little along the outline (3 of 48, under an eighth of the way round) are the user's.
  Points slid = moved;
  std::rotate(slid.begin(), slid.begin() + 3, slid.end());
  EXPECT_EQ(cmocap::directed_like(slid, reference, true), slid);
  EXPECT_EQ(cmocap::directed_like(reference, reference, true), reference);
}

TEST(KeyDirection, ACorrectionDrawnTheOtherWayGoesOnTheContoursWay) {
  const int last = 8, n = 60;
  cmocap::InMemoryFrames frames(blob_frames(last + 1, blob_centre));
  cmocap::FrameTracker tracker(frames, 0, last, {{blob(blob_centre(0), n), true, {}}});
  for (int t = 0; t < 4; ++t) tracker.advance();
  // The user redraws the contour at frame 4, the other way round and from another point.
  Points redrawn = blob(blob_centre(4), n);
  std::reverse(redrawn.begin(), redrawn.end());
  std::rotate(redrawn.begin(), redrawn.begin() + 7, redrawn.end());
  tracker.set_points(0, redrawn);
  const Points at_correction = tracker.points(0);
  const Points truth = blob(blob_centre(4), n);
  for (int i = 0; i < n; ++i) EXPECT_LT(glm::distance(at_correction[static_cast<size_t>(i)], truth[static_cast<size_t>(i)]), 1e-9) << i;
  while (!tracker.done()) {
    const cmocap::TrackedFrame f = tracker.advance().front();
    EXPECT_GT(cmocap::signed_area(f.points), 0.0) << "frame " << f.frame;
    double worst = 0.0;
    for (const auto& p : f.points) worst = std::max(worst, off_outline(p, blob_centre(f.frame)));
    EXPECT_LT(worst, 2.0) << "frame " << f.frame;
  }
}

TEST(KeyDirection, StoppingWhileAReversedKeyIsCheckedTracksNothing) {
  const int last = 8, n = 60;
  cmocap::InMemoryFrames frames(blob_frames(last + 1, blob_centre));
  Points key = blob(blob_centre(last), n);
  std::reverse(key.begin(), key.end());
  cmocap::ContourTrack c;
  c.start = 0, c.end = last, c.points = blob(blob_centre(0), n), c.keys = {{last, key}};
  // The key is checked by tracking into its frame first: progress is asked there (nothing done yet, of the
  // range's frames), and stopping there leaves each contour its start.
  std::vector<std::pair<long, long>> told;
  const auto stop_at_once = [&](long done, long total) {
    told.emplace_back(done, total);
    return false;
  };
  const auto out = cmocap::track_contours(frames, {c}, stop_at_once);
  ASSERT_EQ(told.size(), 1u);
  EXPECT_EQ(told[0], std::make_pair(0L, static_cast<long>(2 * last)));  // back from the key, then forward
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].size(), 1u);
  EXPECT_EQ(out[0][0].frame, 0);
  EXPECT_EQ(out[0][0].points, c.points);
  // Going on, the check's frames count for nothing: the tracking reports its own frames as before.
  told.clear();
  const auto go_on = [&](long done, long total) {
    told.emplace_back(done, total);
    return true;
  };
  EXPECT_EQ(cmocap::track_contours(frames, {c}, go_on)[0].size(), static_cast<size_t>(last + 1));
  EXPECT_EQ(told.back(), std::make_pair(static_cast<long>(2 * last), static_cast<long>(2 * last)));
}
