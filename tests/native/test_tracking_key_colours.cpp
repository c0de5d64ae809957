// The object's colours at a key reached while tracking: the mean of those known before and the key's own, so
// that a key drawn across something in front (a post) does not make the post the object. Known answers by
// two ways of computing the same model.
#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>

#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/contour_step.hpp"
#include "cmocap/tracking/segment.hpp"
#include "cmocap/tracking/shared_frame.hpp"
#include "tracking_scenes.hpp"

using cmocap::Points;

namespace {

const cv::Size kSize(240, 200);
const glm::dvec2 kCentre{120.0, 100.0};
constexpr double kRadius = 50.0;

// A disc of `skin` on a yellowish texture; in `post` (when not empty) a bluish bar in front of it.
cv::Mat scene(cv::Scalar skin, cv::Rect post = {}) {
  cv::Mat out = tracking_scenes::paint_disc(tracking_scenes::texture(kSize, {170, 160, 60}, 30.0, 1),
                                            tracking_scenes::texture(kSize, skin, 40.0, 2), kCentre.x, kCentre.y, kRadius);
  if (post.area() > 0) tracking_scenes::texture(kSize, {200, 60, 40}, 30.0, 3)(post).copyTo(out(post));
  return out;
}

const Points& disc() {
  static const Points p = tracking_scenes::circle(kCentre, kRadius, 80);
  return p;
}

double largest_difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

}  // namespace

TEST(KeyColours, AKeyAfterAnEarlierOneLearnsTheMeanOfBothInsides) {
  const cmocap::TrackSettings s;
  const cv::Mat start = scene({40, 70, 190}), key = scene({40, 70, 190}, cv::Rect(105, 0, 30, 200));
  const cmocap::AppearanceModel before = cmocap::learn_appearance(start, disc(), s);
  const cmocap::AppearanceModel own = cmocap::learn_appearance(key, disc(), s);
  const cmocap::AppearanceModel both = cmocap::learn_appearance(key, disc(), s, &before);
  ASSERT_FALSE(before.colours.empty());
  ASSERT_FALSE(own.colours.empty());
  cv::Mat mean;
  cv::addWeighted(before.colours.inside, 0.5, own.colours.inside, 0.5, 0.0, mean);
  EXPECT_LT(largest_difference(both.colours.inside, mean), 1e-7);
  EXPECT_EQ(largest_difference(both.colours.outside, own.colours.outside), 0.0);  // the key's surroundings
  // The post's colour: half as much the object's as the key alone makes it.
  const cv::Vec3b post(200, 60, 40);
  EXPECT_GT(both.object_ratio.at(post), own.object_ratio.at(post) + 0.5);
  // The tables and the local colours are made from the blended model.
  const cmocap::LogRatioTable table(both.colours, std::numeric_limits<float>::max());
  EXPECT_FLOAT_EQ(both.object_ratio.at(post), table.at(post));
  EXPECT_EQ(both.local.points, static_cast<int>(disc().size()));
}

TEST(KeyColours, WithoutAnEarlierKeyOrBinnedOtherwiseTheKeysOwn) {
  const cmocap::TrackSettings s;
  const cv::Mat key = scene({40, 70, 190}, cv::Rect(105, 0, 30, 200));
  const cmocap::AppearanceModel own = cmocap::learn_appearance(key, disc(), s);
  cmocap::AppearanceModel other = cmocap::learn_appearance(scene({60, 60, 60}), disc(), s);
  other.colours.stretch = 2.0;  // learned with faded colours stretched: its cells are not the key's
  const cmocap::AppearanceModel* const earliers[] = {nullptr, &other};
  for (const cmocap::AppearanceModel* earlier : earliers) {
    const cmocap::AppearanceModel m = cmocap::learn_appearance(key, disc(), s, earlier);
    EXPECT_EQ(largest_difference(m.colours.inside, own.colours.inside), 0.0);
  }
}

TEST(KeyColours, ARunRestartedAtAKeyKeepsHalfTheColoursItKnew) {
  // restart_run at the start, then at a key of the same run (as a sweep reaching a key, or a correction);
  // without region growth at keys, which would learn the colours again from a grown contour.
  cmocap::TrackSettings s;
  s.grow_reach = 0.0;
  const cv::Mat start = scene({40, 70, 190}), key = scene({40, 70, 190}, cv::Rect(105, 0, 30, 200));
  cmocap::InMemoryFrames frames({start, key});
  cmocap::SharedFrames shared(frames);
  cmocap::ContourRun run(true, s);
  cmocap::restart_run(run, shared.get(0), disc());
  const cmocap::AppearanceModel before = run.model;
  cmocap::restart_run(run, shared.get(1, 0), disc());
  const cmocap::AppearanceModel expected = cmocap::learn_appearance(key, disc(), s, &before);
  EXPECT_LT(largest_difference(run.model.colours.inside, expected.colours.inside), 1e-7);
  // A fresh run at the key learns the key's own.
  cmocap::ContourRun fresh(true, s);
  cmocap::restart_run(fresh, shared.get(1, 0), disc());
  EXPECT_EQ(largest_difference(fresh.model.colours.inside, cmocap::learn_appearance(key, disc(), s).colours.inside), 0.0);
}
