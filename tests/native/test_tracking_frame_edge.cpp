// Objects cut off by the image's edge: the contour's stretch along the edge stays there while the object comes
// in across it, and leaves it once the object is in.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

namespace {

using cmocap::Points;

// Distance from p to the outline of what is in the image (x >= 0) of the disc at c, radius r: its arc there,
// and where the disc crosses the left edge, the stretch of the edge between.
double to_visible_outline(glm::dvec2 p, glm::dvec2 c, double r) {
  const glm::dvec2 on_circle = c + r * (p - c) / std::max(glm::distance(p, c), 1e-9);
  double best = on_circle.x >= 0.0 ? std::abs(glm::distance(p, c) - r) : 1e9;
  if (c.x < r) {
    const double half = std::sqrt(r * r - c.x * c.x);
    best = std::min(best, std::hypot(p.x, std::max(0.0, std::abs(p.y - c.y) - half)));
  }
  return best;
}

// The 60-point outline of what is in the image (x >= 0) of the disc at c, radius r.
Points visible_outline(glm::dvec2 c, double r) {
  Points start = tracking_scenes::circle(c, r, 80);
  for (auto& p : start) p.x = std::max(p.x, 0.0);
  return cmocap::resample_by_arc_length(start, true, 60);
}

// Tracks a textured disc (radius r, centre (x0 + speed t, y) at frame t, t = 0..10) coming in across the
// left edge of an image of `size`, from the outline of what is in at frame 0, and checks every frame's points
// against the outline of what is in then; at the end the contour holds the whole disc.
void expect_tracked_as_it_comes_in(cv::Size size, double r, double x0, double speed) {
  const double y = 0.5 * size.height;
  const auto centre = [&](int t) { return glm::dvec2(x0 + speed * t, y); };
  const std::vector<cv::Mat> frames = tracking_scenes::moving_disc_frames(size, r, centre, 11);
  const Points start = visible_outline(centre(0), r);

  cmocap::InMemoryFrames provider(frames);
  // The clip's own pixels: its speeds are set against the search's reach there (scaled up to 854 px, the
  // search reaches a fifth as far in the clip, and points near the edge lag 3-5 px for a frame or two:
  // docs/benchmarks.md, "Small clips").
  cmocap::TrackSettings own;
  own.min_working_size = 0;
  const auto tracked = cmocap::track_range(provider, 0, 10, start, {}, true, own);
  ASSERT_EQ(tracked.size(), 11u);
  for (const auto& f : tracked) {
    SCOPED_TRACE("frame " + std::to_string(f.frame));
    int on_edge = 0;
    for (size_t i = 0; i < f.points.size(); ++i) {
      EXPECT_LT(to_visible_outline(f.points[i], centre(f.frame), r), 1.5) << "point " << i;
      on_edge += f.points[i].x < 1.0;
    }
    if (centre(f.frame).x < r - 2.0) {
      EXPECT_GE(on_edge, 3);  // the disc still crosses the edge: part of the contour runs along it
    }
  }
  const Points& last = tracked.back().points;
  EXPECT_GT(std::abs(cmocap::signed_area(last)), 0.95 * M_PI * r * r);
  for (const auto& p : last) EXPECT_LT(std::abs(glm::distance(p, centre(10)) - r), 1.5);
}

}  // namespace

TEST(TrackingFrameEdge, ADiscComingInFastAcrossTheEdgeIsTrackedWholeAsItComesIn) {
  // 40 % out at the start, 30 px a frame: further than the boundary search reaches. Carried by the disc's
  // motion instead, the stretch along the edge moves 30 px into the disc at the first step and the search
  // cannot bring it back out.
  expect_tracked_as_it_comes_in(cv::Size(400, 160), 50.0, 10.0, 30.0);
}

TEST(TrackingFrameEdge, ADiscComingInSlowlyIsLetGoOfByTheEdgeOnceItIsIn) {
  // A third out, 10 px a frame: in by frame 3, after which no point may stay behind on the edge.
  expect_tracked_as_it_comes_in(cv::Size(160, 120), 30.0, 10.0, 10.0);
}

TEST(TrackingFrameEdge, ADiscLeavingAcrossTheEdgeIsNotHeldBack) {
  // The other way round: the whole disc moves out across the left edge until a third of it is out. The points
  // on the arc that leaves go out with it (they are flagged and shown on the edge), the others stay on the arc.
  const double radius = 30.0;
  const auto centre = [](int t) { return glm::dvec2(70.0 - 6.0 * t, 60.0); };
  cmocap::InMemoryFrames provider(tracking_scenes::moving_disc_frames(cv::Size(160, 120), radius, centre, 11));
  const auto tracked = cmocap::track_range(provider, 0, 10, tracking_scenes::circle(centre(0), radius, 60), {}, true, {});
  ASSERT_EQ(tracked.size(), 11u);
  for (const auto& f : tracked) {
    SCOPED_TRACE("frame " + std::to_string(f.frame));
    for (size_t i = 0; i < f.points.size(); ++i)
      EXPECT_LT(to_visible_outline(f.points[i], centre(f.frame), radius), 1.5) << "point " << i;
  }
  int flagged = 0;
  for (const bool out : tracked.back().outside) flagged += out;
  EXPECT_GE(flagged, 5);
}

TEST(TrackingFrameEdge, AClipScaledUpHoldsTheStretchOnItsOwnEdge) {
  // The slow disc above with the default settings: the 160 px clip is scaled up 5.3x, and its edge pixels'
  // centres lie 2.2 px inside the working image's border. The stretch along the edge is held on the clip's
  // edge (it followed the disc 5 px into it when held on the working image's), and the disc ends up whole.
  const cv::Size size(160, 120);
  const double r = 30.0;
  const auto centre = [](int t) { return glm::dvec2(10.0 + 10.0 * t, 60.0); };
  const Points start = visible_outline(centre(0), r);
  cmocap::InMemoryFrames provider(tracking_scenes::moving_disc_frames(size, r, centre, 11));
  ASSERT_GT(cmocap::TrackSettings{}.min_working_size, 5 * size.width);
  const auto tracked = cmocap::track_range(provider, 0, 10, start, {}, true, {});
  int on_edge = 0;
  for (const auto& p : tracked[1].points) {
    EXPECT_LT(to_visible_outline(p, centre(1), r), 1.5);
    on_edge += p.x < 1.0;
  }
  EXPECT_GE(on_edge, 3);
  for (const auto& p : tracked.back().points) EXPECT_LT(std::abs(glm::distance(p, centre(10)) - r), 1.5);
}
