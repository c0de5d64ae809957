// A contour that follows another is carried along by that one's motion: carried_along on known motions, an
// open arc of a turning disc's rim riding on the disc's outline over a background moving the other way (with
// keys of its own, tracked backwards), the interactive tracker giving what track_contours gives, and bad
// `follow` indices.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/contours/propagate.hpp"
#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/sweep.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The points of `contour` each moved by `motion`.
template <typename Motion>
Points moved(const Points& contour, Motion motion) {
  Points out;
  for (const auto& p : contour) out.push_back(motion(p));
  return out;
}

// A textured disc turning and moving right over a textured background moving left: the texture next to
// the rim on the outside moves against the disc.
struct CounterScene {
  cv::Size size{260, 200};
  double radius = 45.0;
  double spin = 3.0 * kPi / 180.0;  // rad per frame
  glm::dvec2 centre(int t) const { return {100.0 + 2.0 * t, 100.0}; }

  cv::Mat frame(int t, const cv::Mat& background, const cv::Mat& skin) const {
    cv::Mat ground;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -3.0 * t, 0, 1, 0);
    cv::warpAffine(background, ground, shift, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::Mat turn = cv::getRotationMatrix2D(cv::Point2f(100.0F, 100.0F), -spin * t * 180.0 / kPi, 1.0);
    turn.at<double>(0, 2) += centre(t).x - 100.0;
    cv::Mat disc;
    cv::warpAffine(skin, disc, turn, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return tracking_scenes::paint_disc(ground, disc, centre(t).x, centre(t).y, radius);
  }

  std::vector<cv::Mat> frames(int count) const {
    const cv::Mat background = tracking_scenes::texture(size, {170, 160, 60}, 60.0, 11);
    const cv::Mat skin = tracking_scenes::texture(size, {40, 70, 190}, 60.0, 12);
    std::vector<cv::Mat> out;
    for (int t = 0; t < count; ++t) out.push_back(frame(t, background, skin));
    return out;
  }

  Points outline(int n = 48) const { return tracking_scenes::circle(centre(0), radius, n); }
  Points top_arc() const { return arc(-0.75 * kPi, -0.25 * kPi, 20); }

  // The open arc over the disc's top from angle a0 to a1 (image angles: y down), n points, at frame 0.
  Points arc(double a0, double a1, int n) const {
    Points out;
    for (int i = 0; i < n; ++i) {
      const double a = a0 + (a1 - a0) * i / (n - 1);
      out.push_back(centre(0) + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return out;
  }
};

// As in TrackingSynthetic's disc: sub-pixel settings for the outline, no snake (the texture has edges of its
// own: these tests measure the motion).
cmocap::TrackSettings subpixel() {
  cmocap::TrackSettings s;
  s.lk_window = 11;
  s.segment_tolerance = 1.0;
  s.snake = false;
  return s;
}

cmocap::TrackSettings no_snake() {
  cmocap::TrackSettings s;
  s.snake = false;
  return s;
}

double worst_off_rim(const Points& points, glm::dvec2 centre, double radius) {
  double worst = 0.0;
  for (const auto& p : points) worst = std::max(worst, std::abs(glm::distance(p, centre) - radius));
  return worst;
}

}  // namespace

TEST(CarriedAlong, ATranslationCarriesEveryPointExactly) {
  const Points outline = tracking_scenes::circle({50, 60}, 20, 32);
  const auto shift = [](glm::dvec2 p) { return p + glm::dvec2(3.5, -2.0); };
  const Points points{{50, 40}, {55, 60}, {200, -30}};  // on the outline, inside, far away
  const Points carried = cmocap::carried_along(outline, moved(outline, shift), points);
  for (size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(carried[k].x, shift(points[k]).x, 1e-9);
    EXPECT_NEAR(carried[k].y, shift(points[k]).y, 1e-9);
  }
}

TEST(CarriedAlong, PointsOnATurningAndGrowingOutlineStayOnIt) {
  const glm::dvec2 c(100, 80);
  const double r = 50.0, turn = 0.2, grow = 1.1;
  const auto motion = [&](glm::dvec2 p) {
    const glm::dvec2 d = p - c;
    return c + grow * glm::dvec2(std::cos(turn) * d.x - std::sin(turn) * d.y, std::sin(turn) * d.x + std::cos(turn) * d.y);
  };
  const Points outline = tracking_scenes::circle(c, r, 48);
  // Points on the outline between its points: each goes where the motion takes it, to a small part of a px.
  Points between;
  for (int k = 0; k < 10; ++k) between.push_back(c + r * glm::dvec2(std::cos(0.37 * k + 0.05), std::sin(0.37 * k + 0.05)));
  const Points carried = cmocap::carried_along(outline, moved(outline, motion), between);
  for (size_t k = 0; k < between.size(); ++k) EXPECT_LT(glm::distance(carried[k], motion(between[k])), 0.1) << k;
}

TEST(CarriedAlong, RejectsAnEmptyOrMismatchedContour) {
  const Points outline = tracking_scenes::circle({50, 60}, 20, 12);
  EXPECT_THROW(cmocap::carried_along({}, {}, {{1, 2}}), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::carried_along(outline, Points(outline.begin(), outline.end() - 1), {{1, 2}}),
               cmocap::InvalidArgument);
}

TEST(TrackingFollow, AnArcOfTheRimRidesOnTheDiscOutlineAndTurnsWithIt) {
  const CounterScene scene;
  const int count = 10;
  cmocap::InMemoryFrames frames(scene.frames(count));
  const Points outline = scene.outline(), arc = scene.top_arc();
  const cmocap::ContourTrack whole{0, count - 1, outline, {}, true, subpixel()};
  cmocap::ContourTrack piece{0, count - 1, arc, {}, false, no_snake()};

  piece.follow = 0;
  const auto together = cmocap::track_contours(frames, {whole, piece});
  for (const auto& f : together[1]) EXPECT_LT(worst_off_rim(f.points, scene.centre(f.frame), scene.radius), 1.0) << f.frame;
  // No sliding along the rim: the arc's points turn with the disc.
  for (size_t i : {size_t{0}, size_t{10}, arc.size() - 1}) {
    const glm::dvec2 d0 = arc[i] - scene.centre(0), d = together[1].back().points[i] - scene.centre(count - 1);
    const double turned = std::remainder(std::atan2(d.y, d.x) - std::atan2(d0.y, d0.x), 2.0 * kPi);
    EXPECT_NEAR(turned, scene.spin * (count - 1), 2.0 / scene.radius) << "point " << i;
  }

  // The followed contour is tracked as it is alone.
  const auto whole_alone = cmocap::track_contours(frames, {whole})[0];
  for (size_t f = 0; f < whole_alone.size(); ++f)
    for (size_t i = 0; i < outline.size(); ++i) {
      EXPECT_EQ(together[0][f].points[i].x, whole_alone[f].points[i].x);
      EXPECT_EQ(together[0][f].points[i].y, whole_alone[f].points[i].y);
    }

  // On its own the arc's motion fit reads the background moving the other way too, and slips off the rim.
  piece.follow = -1;
  const auto alone = cmocap::track_contours(frames, {piece})[0];
  EXPECT_GT(worst_off_rim(alone.back().points, scene.centre(count - 1), scene.radius), 10.0);
}

TEST(TrackingFollow, AFollowerWithKeysOrTrackedBackIsCarriedByTheFollowedContoursFrames) {
  // Keys on the arc only (its legs back from them have no leg of the outline to follow), or beyond the
  // outline's last key, or the arc tracked backwards while the outline goes forwards: it is carried by the
  // outline's final frames instead.
  const CounterScene scene;
  const int count = 10;
  cmocap::InMemoryFrames frames(scene.frames(count));
  const cmocap::TrackSettings open = no_snake();
  const cmocap::ContourTrack whole{0, count - 1, scene.outline(), {}, true, subpixel()};
  const Points arc = scene.top_arc();

  const auto turned = [&scene](int t) {
    return [&scene, t](glm::dvec2 p) {
      const glm::dvec2 d = p - scene.centre(0);
      const double a = scene.spin * t;
      return scene.centre(t) + glm::dvec2(std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y);
    };
  };
  const auto arc_at = [&](int t) { return moved(arc, turned(t)); };
  cmocap::ContourTrack keyed{0, count - 1, arc, {{5, arc_at(5)}, {9, arc_at(9)}}, false, open};
  keyed.follow = 0;
  cmocap::ContourTrack backwards{count - 1, 0, arc_at(count - 1), {}, false, open};
  backwards.follow = 0;
  // An outline with a key at frame 4 only (its points where the disc took them) is tracked back from there,
  // not from the arc's last key.
  cmocap::ContourTrack whole_keyed = whole;
  whole_keyed.keys = {{4, moved(whole.points, turned(4))}};
  cmocap::ContourTrack keyed_beyond = keyed;
  keyed_beyond.follow = 3;
  const auto together = cmocap::track_contours(frames, {whole, keyed, backwards, whole_keyed, keyed_beyond});
  for (size_t k : {size_t{1}, size_t{2}, size_t{4}})
    for (const auto& f : together[k])
      EXPECT_LT(worst_off_rim(f.points, scene.centre(f.frame), scene.radius), 1.0) << "contour " << k << " frame " << f.frame;
  EXPECT_EQ(together[1][5].points[3].x, arc_at(5)[3].x);  // a key, as given
  EXPECT_EQ(together[2].back().frame, 0);
}

TEST(TrackingFollow, AFollowerKeepsItsSpacingWhenTheFollowedPointsSlideUnevenly) {
  // A still disc whose carrier (the followed contour's frames) stays on the rim while its points slide
  // round it unevenly, bunching up towards the top: the arc over the top goes where the carrier takes its
  // ends, its points evenly spaced between them, not bunched with the carrier's.
  const CounterScene scene;
  const int count = 6;
  std::vector<cv::Mat> still(count, scene.frames(1).front());
  cmocap::InMemoryFrames frames(still);
  cmocap::Leg leg;
  leg.first = 0;
  leg.last = count - 1;
  leg.closed = false;
  leg.settings.snake = false;
  const Points arc = scene.top_arc();
  leg.anchors = {{0, arc}};
  for (int t = 0; t < count; ++t) {
    Points rim;
    for (int i = 0; i < 48; ++i) {
      const double a = 2.0 * kPi * i / 48;
      const double slid = a - 0.15 * t * std::sin(a + 0.5 * kPi);  // towards the top (angle -pi/2)
      rim.push_back(scene.centre(0) + scene.radius * glm::dvec2(std::cos(slid), std::sin(slid)));
    }
    leg.carrier[t] = {t, rim, 0.9, {}};
  }
  cmocap::Sweep sweep(frames, 1, {leg});
  const auto gaps = [](const Points& p) {
    double lo = 1e9, hi = 0.0;
    for (size_t i = 0; i + 1 < p.size(); ++i) lo = std::min(lo, glm::distance(p[i], p[i + 1])), hi = std::max(hi, glm::distance(p[i], p[i + 1]));
    return hi / lo;
  };
  while (!sweep.done()) {
    const auto step = sweep.advance();
    ASSERT_TRUE(step[0]);
    EXPECT_LT(gaps(step[0]->points), 1.05) << "frame " << step[0]->frame;
    EXPECT_LT(worst_off_rim(step[0]->points, scene.centre(0), scene.radius), 0.5) << "frame " << step[0]->frame;
  }
  // Carried point by point, the same arc bunches up.
  Points carried = arc;
  for (int t = 1; t < count; ++t) carried = cmocap::carried_along(leg.carrier[t - 1].points, leg.carrier[t].points, carried);
  EXPECT_GT(gaps(carried), 1.3);
}

TEST(TrackingFollow, AFollowerAtAnotherWorkingScaleIsCarriedInTheClipsPixels) {
  // A 1200 px wide clip: the outline is tracked at the default working size (960 px, scale 0.8), the arc on
  // the clip's own pixels (working_size 0).
  CounterScene scene;
  scene.size = cv::Size(1200, 900);
  const int count = 6;
  cmocap::InMemoryFrames frames(scene.frames(count));
  cmocap::TrackSettings open = no_snake();
  open.working_size = 0;
  const cmocap::ContourTrack whole{0, count - 1, scene.outline(), {}, true, {}};
  cmocap::ContourTrack piece{0, count - 1, scene.top_arc(), {}, false, open};
  piece.follow = 0;
  const auto together = cmocap::track_contours(frames, {whole, piece});
  for (const auto& f : together[1]) EXPECT_LT(worst_off_rim(f.points, scene.centre(f.frame), scene.radius), 1.5) << f.frame;
}

TEST(TrackingFollow, TheFrameTrackerCarriesAFollowerAsTrackContoursDoes) {
  const CounterScene scene;
  const int count = 6;
  cmocap::InMemoryFrames frames(scene.frames(count));
  const Points outline = scene.outline(), arc = scene.top_arc();
  cmocap::ContourTrack piece{0, count - 1, arc, {}, false, {}};
  piece.follow = 1;  // the followed contour may come after its follower
  const auto ranged = cmocap::track_contours(frames, {piece, cmocap::ContourTrack{0, count - 1, outline, {}, true, {}}});
  cmocap::FrameTracker tracker(frames, 0, count - 1, {{arc, false, {}, 1}, {outline, true, {}}});
  for (int f = 1; f < count; ++f) {
    const auto step = tracker.advance();
    for (size_t k = 0; k < 2; ++k)
      for (size_t i = 0; i < step[k].points.size(); ++i) {
        EXPECT_EQ(step[k].points[i].x, ranged[k][static_cast<size_t>(f)].points[i].x) << k << " " << f << " " << i;
        EXPECT_EQ(step[k].points[i].y, ranged[k][static_cast<size_t>(f)].points[i].y) << k << " " << f << " " << i;
      }
  }
}

TEST(TrackingFollow, BadFollowIndicesAreRejectedBeforeAnyWork) {
  const CounterScene scene;
  cmocap::InMemoryFrames frames(scene.frames(2));
  const Points outline = scene.outline(24);
  const auto contour = [&](int follow) {
    cmocap::ContourTrack c{0, 1, outline, {}, true, {}};
    c.follow = follow;
    return c;
  };
  EXPECT_THROW(cmocap::track_contours(frames, {contour(-1), contour(2)}), cmocap::InvalidArgument);  // no such contour
  EXPECT_THROW(cmocap::track_contours(frames, {contour(0)}), cmocap::InvalidArgument);               // itself
  EXPECT_THROW(cmocap::track_contours(frames, {contour(-1), contour(0), contour(1)}), cmocap::InvalidArgument);  // a chain
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 1, {{outline, true, {}, 1}}), cmocap::InvalidArgument);
  EXPECT_NO_THROW(cmocap::track_contours(frames, {contour(-1), contour(0), contour(0)}));  // two followers of one
}
