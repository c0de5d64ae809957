// Tracking settings outside what they can be are refused by name before any work: NaN, negative sizes, shares
// above 1, values that would overflow a raster. The switches documented as "0: off" stay allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cmocap/core/errors.hpp"
#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/frame_tracker.hpp"
#include "cmocap/tracking/settings.hpp"
#include "cmocap/tracking/snake.hpp"
#include "tracking_scenes.hpp"

using cmocap::TrackSettings;

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct BadValue {
  std::string field;
  std::function<void(TrackSettings&)> set;
};

// The message validate_settings gives for `s`, or "" when it accepts them.
std::string refusal(const TrackSettings& s) {
  try {
    cmocap::validate_settings(s);
  } catch (const cmocap::InvalidArgument& e) {
    return e.what();
  }
  return "";
}

// Frames that count how often they are read.
class CountingFrames : public cmocap::FrameProvider {
 public:
  explicit CountingFrames(std::vector<cv::Mat> frames) : frames_(std::move(frames)) {}
  int frame_count() const override { return static_cast<int>(frames_.size()); }
  cv::Size frame_size() const override { return frames_.front().size(); }
  cv::Mat frame(int index) override {
    cmocap::check_frame_index(index, frame_count());
    ++reads;
    return frames_[static_cast<size_t>(index)];
  }
  int reads = 0;

 private:
  std::vector<cv::Mat> frames_;
};

}  // namespace

TEST(TrackingSettings, TheDefaultsAreValid) {
  EXPECT_EQ(refusal(TrackSettings{}), "");
  EXPECT_NO_THROW(cmocap::validate_snake_settings(cmocap::SnakeSettings{}));
}

TEST(TrackingSettings, EachFieldOutsideItsRangeIsRefusedByName) {
  const std::vector<BadValue> bad = {
      {"working_size", [](TrackSettings& s) { s.working_size = -1; }},
      {"min_working_size", [](TrackSettings& s) { s.min_working_size = 100000; }},
      {"max_spacing", [](TrackSettings& s) { s.max_spacing = kNan; }},
      {"lk_window", [](TrackSettings& s) { s.lk_window = 2; }},
      {"lk_levels", [](TrackSettings& s) { s.lk_levels = -1; }},
      {"lk_iterations", [](TrackSettings& s) { s.lk_iterations = 0; }},
      {"lk_epsilon", [](TrackSettings& s) { s.lk_epsilon = -0.1; }},
      {"max_corners", [](TrackSettings& s) { s.max_corners = -1; }},
      {"fb_threshold", [](TrackSettings& s) { s.fb_threshold = kNan; }},
      {"coarse_match_below", [](TrackSettings& s) { s.coarse_match_below = 1.5; }},
      {"coarse_match_reach", [](TrackSettings& s) { s.coarse_match_reach = -1; }},
      {"ransac_threshold", [](TrackSettings& s) { s.ransac_threshold = 0.0; }},
      {"feature_band", [](TrackSettings& s) { s.feature_band = kInf; }},
      {"local_radius", [](TrackSettings& s) { s.local_radius = -0.2; }},
      {"search_range", [](TrackSettings& s) { s.search_range = 1e12; }},
      {"search_refine_range", [](TrackSettings& s) { s.search_refine_range = kNan; }},
      {"search_refine_passes", [](TrackSettings& s) { s.search_refine_passes = -1; }},
      {"search_edge_weight", [](TrackSettings& s) { s.search_edge_weight = kNan; }},
      {"search_edge_contrast", [](TrackSettings& s) { s.search_edge_contrast = 0.0; }},
      {"search_prior_weight", [](TrackSettings& s) { s.search_prior_weight = -1.0; }},
      {"search_smoothness", [](TrackSettings& s) { s.search_smoothness = kNan; }},
      {"search_depth", [](TrackSettings& s) { s.search_depth = -3.0; }},
      {"colour_band", [](TrackSettings& s) { s.colour_band = -1.0; }},
      {"background_update", [](TrackSettings& s) { s.background_update = 2.0; }},
      {"grow_reach", [](TrackSettings& s) { s.grow_reach = 1e12; }},
      {"grow_threshold", [](TrackSettings& s) { s.grow_threshold = kNan; }},
      {"grow_min_area", [](TrackSettings& s) { s.grow_min_area = -0.01; }},
      {"reacquire_ratio", [](TrackSettings& s) { s.reacquire_ratio = kNan; }},
      {"segment_band", [](TrackSettings& s) { s.segment_band = -1.0; }},
      {"grabcut_iterations", [](TrackSettings& s) { s.grabcut_iterations = -1; }},
      {"segment_max_pixels", [](TrackSettings& s) { s.segment_max_pixels = -1.0; }},
      {"spacing_weight", [](TrackSettings& s) { s.spacing_weight = kNan; }},
      {"even_spacing", [](TrackSettings& s) { s.even_spacing = 1.5; }},
      {"segment_tolerance", [](TrackSettings& s) { s.segment_tolerance = -1.0; }},
      {"min_agreement", [](TrackSettings& s) { s.min_agreement = kNan; }},
      {"snake_settings.elasticity", [](TrackSettings& s) { s.snake_settings.elasticity = -1.0; }},
      {"snake_settings.stiffness", [](TrackSettings& s) { s.snake_settings.stiffness = kNan; }},
      {"snake_settings.edge_weight", [](TrackSettings& s) { s.snake_settings.edge_weight = kNan; }},
      {"snake_settings.edge_sigma", [](TrackSettings& s) { s.snake_settings.edge_sigma = -5.0; }},
      {"snake_settings.edge_contrast", [](TrackSettings& s) { s.snake_settings.edge_contrast = 0.0; }},
      {"snake_settings.gvf_mu", [](TrackSettings& s) { s.snake_settings.gvf_mu = 0.3; }},
      {"snake_settings.gvf_iterations", [](TrackSettings& s) { s.snake_settings.gvf_iterations = -1; }},
      {"snake_settings.gravity.x", [](TrackSettings& s) { s.snake_settings.gravity.x = kNan; }},
      {"snake_settings.gravity.y", [](TrackSettings& s) { s.snake_settings.gravity.y = 1e9; }},
      {"snake_settings.step", [](TrackSettings& s) { s.snake_settings.step = kNan; }},
      {"snake_settings.iterations", [](TrackSettings& s) { s.snake_settings.iterations = -1; }},
  };
  for (const BadValue& b : bad) {
    TrackSettings s;
    b.set(s);
    const std::string message = refusal(s);
    EXPECT_NE(message.find("settings." + b.field + " must be"), std::string::npos) << b.field << ": " << message;
  }
}

TEST(TrackingSettings, TheDocumentedOffSwitchesAndLimitsAreAllowed) {
  TrackSettings s;
  s.working_size = 0;
  s.min_working_size = 0;
  s.max_spacing = 0.0;
  s.lk_levels = 0;
  s.max_corners = 0;
  s.fb_threshold = kInf;  // no forward-backward check
  s.coarse_match_reach = 0;
  s.local_radius = 0.0;
  s.search_refine_range = 0.0;
  s.search_refine_passes = 0;
  s.search_depth = 0.0;
  s.grow_reach = 0.0;
  s.grow_threshold = -2.0;  // a log ratio: any sign
  s.reacquire_ratio = 0.0;
  s.reacquire_frames = -1;  // as long as the run lasts
  s.segment_max_pixels = 0.0;
  s.snake_settings.edge_weight = 0.0;
  s.snake_settings.edge_sigma = 0.0;
  s.snake_settings.iterations = 0;
  s.snake_settings.gravity = {0.0, -3.0};
  EXPECT_EQ(refusal(s), "");
}

TEST(TrackingSettings, EveryEntryPointRefusesThemBeforeReadingAFrame) {
  const cv::Mat image = tracking_scenes::texture({80, 60}, {120, 120, 120}, 30.0, 1);
  const cmocap::Points square{{20, 20}, {50, 20}, {50, 40}, {20, 40}};
  TrackSettings bad;
  bad.lk_window = -5;  // OpenCV's LK would assert deep inside the first step
  CountingFrames frames({image, image, image});
  EXPECT_THROW(cmocap::track_range(frames, 0, 2, square, {}, true, bad), cmocap::InvalidArgument);
  try {
    cmocap::track_contours(frames, {{0, 2, square, {}, true, {}}, {0, 2, square, {}, false, bad}});
    ADD_FAILURE() << "no error";
  } catch (const cmocap::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("contour 1: settings.lk_window"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cmocap::FrameTracker(frames, 0, 2, {{square, true, bad}}), cmocap::InvalidArgument);
  EXPECT_THROW(cmocap::track_step(frames, 0, 1, square, {}, true, bad), cmocap::InvalidArgument);
  EXPECT_EQ(frames.reads, 0);
  cmocap::SnakeSettings snake;
  snake.edge_sigma = -5.0;
  cv::Mat grey(60, 80, CV_8U, cv::Scalar(0));
  EXPECT_THROW(cmocap::relax_snake(square, true, grey, snake), cmocap::InvalidArgument);
}
