// A contour collapsing (a post splitting the object's region) keeps its numbering: a prediction that turns it
// inside out is replaced by the remembered whole contour. Known answer: each point back at its own place.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/contours/propagate.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/contour_step.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::dvec2 kCentre{120.0, 100.0};

// n points round the ellipse of half-axes a (x) and b (y) about kCentre, from angle 0 on.
Points ellipse(double a, double b, int n) {
  Points p;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    p.emplace_back(kCentre.x + a * std::cos(t), kCentre.y + b * std::sin(t));
  }
  return p;
}

// A blue textured ellipse of half-axes 60 x 15 px over a yellowish texture.
cv::Mat flat_ellipse_scene() {
  const cv::Size size(240, 200);
  cv::Mat out = tracking_scenes::texture(size, {170, 160, 60}, 30.0, 1);
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  cv::ellipse(mask, cv::Point(120, 100), cv::Size(60, 15), 0.0, 0.0, 360.0, 255, cv::FILLED);
  tracking_scenes::texture(size, {40, 70, 190}, 40.0, 2).copyTo(out, mask);
  return out;
}

}  // namespace

TEST(TrackingCollapse, APredictionTurnedInsideOutGivesWayToTheRememberedContour) {
  const int n = 60;
  const Points flat = ellipse(60.0, 15.0, n), tall = ellipse(60.0, 40.0, n);
  // The contour was 40 px tall a step before and is 15 px tall now: at constant velocity it would be -10 px
  // tall, mirrored top to bottom, every point on the far side and the contour running the other way round.
  const Points extrapolated = cmocap::extrapolate_contour(tall, 0, flat, 1, 2);
  ASSERT_LT(cmocap::signed_area(extrapolated) * cmocap::signed_area(flat), 0.0);

  const cv::Mat scene = flat_ellipse_scene();
  cmocap::InMemoryFrames frames({scene, scene});
  cmocap::SharedFrames shared(frames);
  cmocap::TrackSettings s;
  s.predict_motion = false;  // the constant-velocity guess
  s.grow_reach = 0.0;
  cmocap::ContourRun run(true, s);
  cmocap::restart_run(run, shared.get(0), flat);
  run.before = tall;
  const cmocap::TrackedFrame out = cmocap::step_run(run, shared.get(0), shared.get(1, 0), nullptr, nullptr, nullptr);
  ASSERT_EQ(out.points.size(), flat.size());
  EXPECT_GT(cmocap::signed_area(out.points) * cmocap::signed_area(flat), 0.0);
  for (int i = 0; i < n; ++i)
    EXPECT_LT(glm::distance(out.points[static_cast<size_t>(i)], flat[static_cast<size_t>(i)]), 2.0) << "point " << i;
}
