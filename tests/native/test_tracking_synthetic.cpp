// The tracker on synthetic frames with known motion: a textured disc that translates and rotates, a straight
// edge moving along its normal, a disc leaving the image and coming back, gravity on a flat image, and bad
// input.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/snake.hpp"
#include "cmocap/tracking/tracker.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct DiscScene {
  cv::Size size{260, 220};
  double radius = 50.0;
  glm::dvec2 centre0{110.0, 100.0};
  glm::dvec2 velocity{1.5, 0.75};     // px per frame
  double spin = 3.0 * kPi / 180.0;    // rad per frame
  glm::dvec2 centre(int t) const { return centre0 + velocity * static_cast<double>(t); }

  cv::Mat frame(int t, const cv::Mat& background, const cv::Mat& skin) const {
    const glm::dvec2 c = centre(t);
    // The disc's texture turns about its centre and moves with it.
    const cv::Mat rot = cv::getRotationMatrix2D(cv::Point2f(static_cast<float>(centre0.x), static_cast<float>(centre0.y)),
                                                -spin * t * 180.0 / kPi, 1.0);
    cv::Mat m = rot.clone();
    m.at<double>(0, 2) += c.x - centre0.x;
    m.at<double>(1, 2) += c.y - centre0.y;
    cv::Mat moved;
    cv::warpAffine(skin, moved, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return tracking_scenes::paint_disc(background, moved, c.x, c.y, radius);
  }
};

}  // namespace

TEST(TrackingSynthetic, TexturedDiscTranslatingAndRotatingStaysOnItsBoundary) {
  const DiscScene scene;
  const cv::Mat background = tracking_scenes::texture(scene.size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture(scene.size, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  const int count = 10;
  for (int t = 0; t < count; ++t) frames.push_back(scene.frame(t, background, skin));
  cmocap::InMemoryFrames provider(frames);

  const Points start = tracking_scenes::circle(scene.centre(0), scene.radius, 48);
  // Sub-pixel settings: a small LK window (less mixing with the static background at the rim), segmentation
  // corrections beyond its pixel precision only, no edge snake (the texture has edges of its own).
  cmocap::TrackSettings ts;
  ts.lk_window = 11;
  ts.segment_tolerance = 1.0;
  ts.snake = false;
  const auto tracked = cmocap::track_range(provider, 0, count - 1, start, {}, true, ts);
  ASSERT_EQ(tracked.size(), static_cast<size_t>(count));
  for (const auto& f : tracked) {
    double worst = 0.0;
    for (const auto& p : f.points) worst = std::max(worst, std::abs(glm::distance(p, scene.centre(f.frame)) - scene.radius));
    EXPECT_LT(worst, 0.5) << "frame " << f.frame;
    EXPECT_GT(f.confidence, 0.5) << "frame " << f.frame;
  }
  // The points turn with the disc (no sliding along the boundary): angle of point 0 follows the spin.
  const glm::dvec2 d = tracked.back().points[0] - scene.centre(count - 1);
  EXPECT_NEAR(std::atan2(d.y, d.x), scene.spin * (count - 1), 2.0 / scene.radius);
}

TEST(TrackingSynthetic, BetweenTwoKeysTheContourStaysOnTheBoundaryAndHandsOverGradually) {
  // The disc only translates; at the key at frame 10 the user slid points along the boundary, point 0 by 60
  // degrees and the others less, down to none on the far side (a slide, not a key drawn anew from another
  // start, which would be numbered as the contour: KeyDirection.*). Averaging the two trackings point by point
  // would cut across the disc (the midpoint of a 60 degree chord lies 6.7 px inside a 50 px circle).
  DiscScene scene;
  scene.spin = 0.0;
  const cv::Mat background = tracking_scenes::texture(scene.size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = tracking_scenes::texture(scene.size, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  const int last = 10;
  for (int t = 0; t <= last; ++t) frames.push_back(scene.frame(t, background, skin));
  cmocap::InMemoryFrames provider(frames);
  const int n = 48;
  const Points start = tracking_scenes::circle(scene.centre(0), scene.radius, n);
  Points key;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n, slid = a + kPi / 3.0 * 0.5 * (1.0 + std::cos(a));
    key.push_back(scene.centre(last) + scene.radius * glm::dvec2(std::cos(slid), std::sin(slid)));
  }
  const auto tracked = cmocap::track_range(provider, 0, last, start, {{last, key}}, true, cmocap::TrackSettings{});
  ASSERT_EQ(tracked.size(), static_cast<size_t>(last + 1));
  const auto angle_of_point_0 = [&](int f) {
    const glm::dvec2 d = tracked[static_cast<size_t>(f)].points[0] - scene.centre(f);
    return std::atan2(d.y, d.x) * 180.0 / kPi;
  };
  double previous = angle_of_point_0(0);
  for (const auto& f : tracked) {
    double worst = 0.0;
    for (const auto& p : f.points) worst = std::max(worst, std::abs(glm::distance(p, scene.centre(f.frame)) - scene.radius));
    EXPECT_LT(worst, 1.5) << "frame " << f.frame;
    // Point 0 goes round from the start's 0 degrees to the key's 60, a little every frame.
    const double a = angle_of_point_0(f.frame);
    EXPECT_GE(a, previous - 0.5) << "frame " << f.frame;
    EXPECT_LE(a - previous, 15.0) << "frame " << f.frame;
    previous = a;
  }
  EXPECT_NEAR(angle_of_point_0(last / 2), 30.0, 8.0);
  EXPECT_NEAR(angle_of_point_0(last), 60.0, 1e-6);
}

namespace {

// An open contour on a straight edge that moves only along its normal (1.5 px a frame over 20 frames): each
// point stays within 1 px of where the edge took it.
void expect_no_creep(const cmocap::TrackSettings& settings) {
  const cv::Size size(200, 160);
  const cv::Mat left = tracking_scenes::texture({400, 160}, {60, 60, 60}, 30.0, 3);
  const cv::Mat right = tracking_scenes::texture({400, 160}, {200, 200, 200}, 30.0, 4);
  const double edge0 = 80.0, speed = 1.5;  // edge x at frame 0, px per frame along +x (its normal)
  std::vector<cv::Mat> frames;
  const int count = 21;
  for (int t = 0; t < count; ++t) {
    const double shift = speed * t;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, shift - 100.0, 0, 1, 0);  // scene slides right
    cv::Mat l, r;
    cv::warpAffine(left, l, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::warpAffine(right, r, m, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::Mat img = r.clone();
    l(cv::Rect(0, 0, static_cast<int>(edge0 + shift), size.height)).copyTo(img(cv::Rect(0, 0, static_cast<int>(edge0 + shift), size.height)));
    frames.push_back(img);
  }
  cmocap::InMemoryFrames provider(frames);
  Points start;
  for (int i = 0; i < 9; ++i) start.emplace_back(edge0 - 0.5, 40.0 + 10.0 * i);
  const auto tracked = cmocap::track_range(provider, 0, count - 1, start, {}, false, settings);
  for (const auto& f : tracked)
    for (size_t i = 0; i < start.size(); ++i) {
      EXPECT_LT(std::abs(f.points[i].y - start[i].y), 1.0) << "frame " << f.frame << " point " << i;
      EXPECT_NEAR(f.points[i].x, start[i].x + speed * f.frame, 1.0) << "frame " << f.frame << " point " << i;
    }
}

}  // namespace

TEST(TrackingSynthetic, OpenContourOnAStraightEdgeMovingAlongItsNormalDoesNotCreep) { expect_no_creep({}); }

TEST(TrackingSynthetic, OpenContourOnAStraightEdgeOfAClipScaledUpDoesNotCreep) {
  // Scaled up 4.27x to 854 px: the motion prediction works on the clip's own pixels (an 11 px LK window on
  // the scaled image saw too little detail to pin the motion along the edge; the points drifted 2 px).
  cmocap::TrackSettings s;
  s.min_working_size = 854;
  expect_no_creep(s);
}

TEST(TrackingSynthetic, GravityMovesAFreeContourInItsDirectionOnAFlatImage) {
  const cv::Mat flat(120, 160, CV_8U, cv::Scalar(128));
  cmocap::SnakeSettings s;
  s.gravity = {0.0, 0.5};
  s.iterations = 20;
  const Points open{{40, 30}, {60, 35}, {80, 32}, {100, 40}};
  const Points moved = cmocap::relax_snake(open, false, flat, s);
  for (size_t i = 0; i < open.size(); ++i) {
    EXPECT_NEAR(moved[i].x, open[i].x, 1e-9);
    EXPECT_NEAR(moved[i].y, open[i].y + 10.0, 1e-9);
  }
  s.fixed_ends = true;
  const Points pinned = cmocap::relax_snake(open, false, flat, s);
  EXPECT_NEAR(pinned.front().y, open.front().y, 1e-12);
  EXPECT_NEAR(pinned.back().y, open.back().y, 1e-12);
  EXPECT_GT(pinned[1].y, open[1].y + 1.0);
}

TEST(TrackingSynthetic, ClassicSnakeShrinksAndEdgesAttract) {
  // Without a rest shape the elasticity shrinks a circle; with a dark disc the edge force holds it there.
  cv::Mat img(200, 200, CV_8U, cv::Scalar(220));
  cv::circle(img, {100, 100}, 40, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
  cmocap::SnakeSettings s;
  s.rest_shape = false;
  s.edge_weight = 0.0;
  s.elasticity = 0.05;
  const Points start = tracking_scenes::circle({100, 100}, 44.0, 40);
  auto mean_radius = [](const Points& p) {
    double r = 0;
    for (const auto& q : p) r += glm::distance(q, glm::dvec2(100, 100));
    return r / static_cast<double>(p.size());
  };
  EXPECT_LT(mean_radius(cmocap::relax_snake(start, true, img, s)), 43.0);
  cmocap::SnakeSettings e;
  e.edge_weight = 4.0;
  e.iterations = 60;
  EXPECT_NEAR(mean_radius(cmocap::relax_snake(start, true, img, e)), 40.0, 1.0);
  e.gradient_vector_flow = true;
  EXPECT_NEAR(mean_radius(cmocap::relax_snake(tracking_scenes::circle({100, 100}, 48.0, 40), true, img, e)), 40.0, 1.5);
}

TEST(TrackingSynthetic, BadInputRaisesAndPointsLeavingTheImageAreFlagged) {
  const cv::Mat flat(60, 80, CV_8UC3, cv::Scalar(90, 90, 90));
  cmocap::InMemoryFrames provider({flat, flat, flat});
  const Points tri{{10, 10}, {30, 10}, {20, 30}};
  cmocap::TrackSettings s;
  EXPECT_THROW(cmocap::track_range(provider, 0, 3, tri, {}, true, s), cmocap::OutOfRange);
  EXPECT_THROW(cmocap::track_range(provider, -1, 2, tri, {}, true, s), cmocap::OutOfRange);
  EXPECT_THROW(cmocap::track_step(provider, 0, 5, tri, {}, true, s), cmocap::OutOfRange);
  EXPECT_THROW(cmocap::track_range(provider, 0, 2, {{1, 1}, {2, 2}}, {}, true, s), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::track_range(provider, 0, 2, {{1, 1}, {2, std::nan("")}, {3, 3}}, {}, true, s),
               cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::track_range(provider, 0, 2, tri, {{1, {{1, 1}, {2, 2}, {3, 3}, {4, 4}}}}, true, s),
               cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::track_step(provider, 0, 1, tri, {{1, 1}, {2, 2}, {3, 3}, {4, 4}}, true, s),
               cmocap::InvalidArgument);

  const Points leaving{{-5, 10}, {30, 10}, {20, 70}};
  const auto out = cmocap::track_range(provider, 2, 0, leaving, {{1, leaving}}, true, s);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].frame, 2);
  EXPECT_EQ(out[2].frame, 0);
  EXPECT_TRUE(out[0].outside[0]);
  EXPECT_FALSE(out[0].outside[1]);
  EXPECT_TRUE(out[0].outside[2]);
}

TEST(TrackingSynthetic, ADiscLeavingTheImageIsShownOnItsBorderAndComesBackWhole) {
  // A textured disc moves left until a quarter of its width is out of the frame, then back. The points that
  // left the image are flagged and returned on its border (x = 0); the tracking goes on from where the
  // motion took them, so that the disc is whole again once it is back in.
  const double radius = 30.0;
  const auto centre = [](int t) { return glm::dvec2(t <= 5 ? 45.0 - 6.0 * t : 15.0 + 6.0 * (t - 5), 60.0); };
  cmocap::InMemoryFrames provider(tracking_scenes::moving_disc_frames(cv::Size(160, 120), radius, centre, 11));
  const auto tracked = cmocap::track_range(provider, 0, 10, tracking_scenes::circle(centre(0), radius, 40), {}, true, {});
  ASSERT_EQ(tracked.size(), 11u);
  for (const auto& f : tracked) {
    SCOPED_TRACE("frame " + std::to_string(f.frame));
    int flagged = 0;
    for (size_t i = 0; i < f.points.size(); ++i) {
      const glm::dvec2 p = f.points[i];
      if (f.outside[i]) {
        ++flagged;
        EXPECT_EQ(p.x, 0.0);  // on the border, at the height where the outline left
        EXPECT_LT(std::abs(glm::distance(p, centre(f.frame)) - radius), radius);
      } else {
        EXPECT_LT(std::abs(glm::distance(p, centre(f.frame)) - radius), 1.5) << "point " << i;
      }
    }
    if (f.frame == 5) {
      EXPECT_GE(flagged, 3);
    }
    if (f.frame <= 1 || f.frame == 10) {
      EXPECT_EQ(flagged, 0);
    }
  }
  // Frame by frame the same: advance() returns them on the border, points() where tracking goes on from.
  cmocap::FrameTracker tracker(provider, 0, 10, {{tracking_scenes::circle(centre(0), radius, 40), true, {}}});
  for (int f = 1; f <= 5; ++f) {
    const cmocap::TrackedFrame got = tracker.advance()[0];
    const cmocap::TrackedFrame& whole = tracked[static_cast<size_t>(f)];
    const Points beyond = tracker.points(0);
    for (size_t i = 0; i < got.points.size(); ++i) {
      EXPECT_EQ(got.points[i].x, whole.points[i].x);
      EXPECT_EQ(got.points[i].y, whole.points[i].y);
      if (got.outside[i]) {
        EXPECT_LT(beyond[i].x, -0.5);
      }
    }
  }
}

TEST(TrackingSynthetic, SnakeSystemSolvesAsTheDenseSystemDoes) {
  // The banded factors against cv::solve of the dense matrix (internal_matrix + I/step, fixed ends' rows
  // identity rows), and A times x against the dense product: closed and open contours, free and fixed ends,
  // sizes where a small closed contour's neighbours coincide (3, 4) and large ones.
  cv::RNG rng(5);
  for (const int n : {2, 3, 4, 5, 7, 8, 50, 201, 300})
    for (const bool closed : {true, false})
      for (const bool fixed : {false, true}) {
        if (closed && (n < 3 || fixed)) continue;
        cmocap::SnakeSettings settings;
        settings.elasticity = 0.07, settings.stiffness = 0.3, settings.step = 0.8, settings.fixed_ends = fixed;
        const cmocap::SnakeSystem system(n, closed, settings);
        cv::Mat dense = cmocap::internal_matrix(n, closed, settings.elasticity, settings.stiffness);
        cv::Mat rhs(n, 2, CV_64F);
        rng.fill(rhs, cv::RNG::UNIFORM, -500.0, 500.0);
        std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n)), ax, ay;
        for (int i = 0; i < n; ++i) x[i] = rhs.at<double>(i, 0), y[i] = rhs.at<double>(i, 1);
        system.internal_times(x, y, ax, ay);
        const cv::Mat product = dense * rhs;
        cv::Mat m = dense + cv::Mat::eye(n, n, CV_64F) / settings.step;
        if (fixed)
          for (int r : {0, n - 1}) m.row(r).setTo(0.0), m.at<double>(r, r) = 1.0;
        cv::Mat expected;
        ASSERT_TRUE(cv::solve(m, rhs, expected, cv::DECOMP_LU));
        system.solve(x, y);
        for (int i = 0; i < n; ++i) {
          SCOPED_TRACE(std::to_string(n) + " points, " + (closed ? "closed" : fixed ? "fixed ends" : "open") + ", row " +
                       std::to_string(i));
          EXPECT_NEAR(ax[i], product.at<double>(i, 0), 1e-9);
          EXPECT_NEAR(ay[i], product.at<double>(i, 1), 1e-9);
          EXPECT_NEAR(x[i], expected.at<double>(i, 0), 1e-9);
          EXPECT_NEAR(y[i], expected.at<double>(i, 1), 1e-9);
        }
      }
}
