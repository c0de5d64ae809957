// Parts of an object found again after an occluder split it, with known answers: a textured ellipse with a
// dark post in front of its middle; the contour holds only the right part, the remembered one the whole.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/reacquire.hpp"
#include "cmocap/tracking/regions.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;
const cv::Size kSize(260, 200);
const cv::Rect kPost(100, 0, 24, 200);  // in front of the ellipse's middle, x 100..123

Points ellipse(int n) {
  Points p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.emplace_back(120.0 + 60.0 * std::cos(a), 90.0 + 40.0 * std::sin(a));
  }
  return p;
}

cv::Mat body_mask() {
  cv::Mat m = cv::Mat::zeros(kSize, CV_8U);
  cv::ellipse(m, cv::Point(120, 90), cv::Size(60, 40), 0.0, 0.0, 360.0, 255, cv::FILLED);
  return m;
}

// A reddish textured body on a yellowish background; with `post`, a dark grey textured post in front.
cv::Mat scene(bool post) {
  cv::Mat out = tracking_scenes::texture(kSize, {170, 160, 60}, 40.0, 1);
  tracking_scenes::texture(kSize, {40, 70, 190}, 60.0, 2).copyTo(out, body_mask());
  if (post) tracking_scenes::texture(kSize, {60, 65, 70}, 30.0, 3)(kPost).copyTo(out(kPost));
  return out;
}

// The outline of the visible body right of the post, as an 80-point closed contour.
Points right_part() {
  cv::Mat right = body_mask();
  right(cv::Rect(0, 0, kPost.x + kPost.width, kSize.height)).setTo(0);
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(right, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Points p;
  for (const auto& q : outlines.at(0)) p.emplace_back(q.x, q.y);
  return cmocap::resample_by_arc_length(p, true, 80);
}

// The key's colours, unclipped (as the tracker keeps them per key), learned on the scene without the post.
cmocap::LogRatioTable key_colours() {
  const cmocap::TrackSettings s;
  return cmocap::LogRatioTable(cmocap::learn_boundary_colours(scene(false), ellipse(120), s),
                               std::numeric_limits<float>::max());
}

cv::Mat filled(const Points& p) { return cmocap::contour_region_mask(p, true, 0.0, cv::Rect(cv::Point(0, 0), kSize)); }

}  // namespace

TEST(Reacquire, JoinsThePartBehindThePostBackWithoutLeaking) {
  const cv::Mat frame = scene(true);
  const Points points = right_part();
  const cmocap::TrackSettings s;
  const cmocap::Growth g = cmocap::reacquire_parts(frame, points, ellipse(120), key_colours(), s);
  ASSERT_EQ(g.points.size(), points.size());
  const cv::Mat region = filled(g.points);

  cv::Mat left = body_mask();
  left(cv::Rect(kPost.x, 0, kSize.width - kPost.x, kSize.height)).setTo(0);
  // The left part (about 40 % of the right one) is in, nearly all of it.
  EXPECT_GT(g.grown, 0.3);
  EXPECT_GT(cv::countNonZero(region & left), 0.9 * cv::countNonZero(left));
  // Nothing of the background: what the region holds beyond the body is the bridge across the post.
  cv::Mat beyond = region & ~body_mask();
  beyond(kPost).setTo(0);
  EXPECT_LT(cv::countNonZero(beyond), 0.02 * cv::countNonZero(region));
}

TEST(Reacquire, LeavesTheContourWhenNothingObjectColouredIsRemembered) {
  const cv::Mat frame = scene(true);
  const Points points = right_part();
  const cmocap::TrackSettings s;
  // Remembered as it is now: nothing to find.
  const cmocap::Growth same = cmocap::reacquire_parts(frame, points, points, key_colours(), s);
  EXPECT_EQ(same.grown, 0.0);
  EXPECT_EQ(same.points, points);
  // The left part gone (background where it was): the remembered outline alone adds nothing.
  cv::Mat hidden = frame.clone();
  cv::Mat left = body_mask();
  left(cv::Rect(kPost.x, 0, kSize.width - kPost.x, kSize.height)).setTo(0);
  tracking_scenes::texture(kSize, {170, 160, 60}, 40.0, 1).copyTo(hidden, left);
  const cmocap::Growth none = cmocap::reacquire_parts(hidden, points, ellipse(120), key_colours(), s);
  EXPECT_EQ(none.grown, 0.0);
  EXPECT_EQ(none.points, points);
}

namespace {

// The clip: the body still, the post sweeping from left of it to right of it, 8 px a frame, then gone.
std::vector<cv::Mat> post_sweep() {
  const cv::Mat clean = scene(false), post = tracking_scenes::texture(kSize, {60, 65, 70}, 30.0, 3);
  std::vector<cv::Mat> frames;
  for (int left = 20; left <= 204; left += 8) {
    cv::Mat f = clean.clone();
    const cv::Rect r = cv::Rect(left, 0, kPost.width, kSize.height) & cv::Rect(cv::Point(0, 0), kSize);
    post(r).copyTo(f(r));
    frames.push_back(f);
  }
  frames.push_back(clean);
  return frames;
}

double overlap_with_body(const Points& p) {
  const cv::Mat region = filled(p), body = body_mask();
  return static_cast<double>(cv::countNonZero(region & body)) / cv::countNonZero(region | body);
}

}  // namespace

TEST(Reacquire, TrackingKeepsTheWholeBodyThroughAPostSweepingAcrossIt) {
  cmocap::InMemoryFrames frames(post_sweep());
  const int last = frames.frame_count() - 1;
  cmocap::TrackSettings s;
  const auto kept = cmocap::track_range(frames, 0, last, ellipse(80), {}, true, s);
  ASSERT_EQ(static_cast<int>(kept.size()), last + 1);
  EXPECT_GT(overlap_with_body(kept.back().points), 0.9);
  // Without it the side the post passes first is lost for good.
  s.reacquire_ratio = 0.0;
  const auto lost = cmocap::track_range(frames, 0, last, ellipse(80), {}, true, s);
  EXPECT_LT(overlap_with_body(lost.back().points), 0.75);
}

namespace {

// The body whole at frame 0, then only its part right of x = 124 (the rest background: it turned away), and
// from frame `patch_from` on a separate object-coloured patch where its left end was (x < 100), 24 px of
// background away from the part, further than the growth reaches.
std::vector<cv::Mat> part_then_patch(int count, int patch_from) {
  const cv::Mat whole = scene(false), background = tracking_scenes::texture(kSize, {170, 160, 60}, 40.0, 1);
  cv::Mat gone = body_mask(), patch = body_mask();
  gone(cv::Rect(124, 0, kSize.width - 124, kSize.height)).setTo(0);
  patch(cv::Rect(100, 0, kSize.width - 100, kSize.height)).setTo(0);
  cv::Mat part = whole.clone(), with_patch;
  background.copyTo(part, gone);
  with_patch = part.clone();
  whole.copyTo(with_patch, patch);
  std::vector<cv::Mat> frames{whole};
  for (int t = 1; t < count; ++t) frames.push_back(t < patch_from ? part : with_patch);
  return frames;
}

double share_inside_patch(const Points& p) {
  cv::Mat patch = body_mask();
  patch(cv::Rect(100, 0, kSize.width - 100, kSize.height)).setTo(0);
  return static_cast<double>(cv::countNonZero(filled(p) & patch)) / cv::countNonZero(patch);
}

}  // namespace

TEST(Reacquire, ARememberedContourNotRenewedForReacquireFramesIsForgotten) {
  cmocap::TrackSettings s;
  ASSERT_EQ(s.reacquire_frames, 30);
  cmocap::InMemoryFrames frames(part_then_patch(40, 35));
  const int last = frames.frame_count() - 1;
  // The whole body was last seen 34 frames before the patch appears: the patch is not taken for its left end.
  const auto kept = cmocap::track_range(frames, 0, last, ellipse(80), {}, true, s);
  ASSERT_EQ(static_cast<int>(kept.size()), last + 1);
  EXPECT_LT(share_inside_patch(kept.back().points), 0.05);
  EXPECT_LT(share_inside_patch(kept[34].points), 0.05);
  // Remembered for as long as the run lasts, the old outline brings the patch in by a bridge.
  s.reacquire_frames = 0;
  const auto joined = cmocap::track_range(frames, 0, last, ellipse(80), {}, true, s);
  EXPECT_GT(share_inside_patch(joined.back().points), 0.8);
  // Within the limit it is joined too (the memory is what brings parts back after an occluder), until the
  // memory, not renewed, is 30 frames old.
  s.reacquire_frames = 30;
  cmocap::InMemoryFrames soon(part_then_patch(40, 20));
  const auto early = cmocap::track_range(soon, 0, last, ellipse(80), {}, true, s);
  EXPECT_GT(share_inside_patch(early[20].points), 0.8);
  EXPECT_GT(share_inside_patch(early[30].points), 0.8);
  EXPECT_LT(share_inside_patch(early.back().points), 0.05);
}
