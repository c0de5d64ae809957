#include "cmocap/tracking/settings.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "cmocap/core/errors.hpp"

namespace cmocap {

namespace {

// Upper bounds that only keep out values no footage needs (they would overflow a raster or an index, or
// take hours): px, counts and weights.
constexpr double kMaxPx = 4096.0, kMaxWeight = 1e6, kMaxCount = 100000.0;

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Throws InvalidArgument naming the field, its allowed values and what it was.
class FieldCheck {
 public:
  explicit FieldCheck(std::string prefix) : prefix_(std::move(prefix)) {}

  // lo <= value <= hi (NaN never is).
  void within(const char* name, double value, double lo, double hi) const {
    if (!(value >= lo && value <= hi)) fail(name, value, "between " + number(lo) + " and " + number(hi));
  }
  // 0 < value <= hi.
  void positive(const char* name, double value, double hi) const {
    if (!(value > 0.0 && value <= hi)) fail(name, value, "above 0 and at most " + number(hi));
  }
  // lo <= value (infinity too: "no limit").
  void at_least(const char* name, double value, double lo) const {
    if (!(value >= lo)) fail(name, value, "at least " + number(lo));
  }
  void finite(const char* name, double value) const {
    if (!std::isfinite(value)) fail(name, value, "finite");
  }

 private:
  [[noreturn]] void fail(const char* name, double value, const std::string& allowed) const {
    throw InvalidArgument(prefix_ + name + " must be " + allowed + " (got " + number(value) + ")");
  }
  std::string prefix_;
};

}  // namespace

void validate_snake_settings(const SnakeSettings& s, const std::string& what) {
  const FieldCheck c(what);
  c.within("elasticity", s.elasticity, 0.0, kMaxWeight);
  c.within("stiffness", s.stiffness, 0.0, kMaxWeight);
  c.within("edge_weight", s.edge_weight, 0.0, kMaxWeight);
  c.within("edge_sigma", s.edge_sigma, 0.0, 64.0);  // the edge tiles' margin is 4 sigma
  c.positive("edge_contrast", s.edge_contrast, kMaxWeight);
  c.positive("gvf_mu", s.gvf_mu, 0.25);  // as gradient_vector_flow takes them: unstable above
  c.within("gvf_iterations", s.gvf_iterations, 0.0, 10000.0);
  c.within("gravity.x", s.gravity.x, -kMaxPx, kMaxPx);
  c.within("gravity.y", s.gravity.y, -kMaxPx, kMaxPx);
  c.positive("step", s.step, kMaxWeight);
  c.within("iterations", s.iterations, 0.0, kMaxCount);
}

void validate_settings(const TrackSettings& s, const std::string& what) {
  const FieldCheck c(what);
  c.at_least("working_size", s.working_size, 0.0);
  c.within("min_working_size", s.min_working_size, 0.0, 8192.0);  // frames are scaled up to it
  c.within("max_spacing", s.max_spacing, 0.0, kMaxPx);
  c.within("lk_window", s.lk_window, 3.0, 255.0);  // OpenCV's LK needs more than 2
  c.within("lk_levels", s.lk_levels, 0.0, 16.0);
  c.within("lk_iterations", s.lk_iterations, 1.0, kMaxCount);
  c.within("lk_epsilon", s.lk_epsilon, 0.0, kMaxPx);
  c.within("max_corners", s.max_corners, 0.0, kMaxCount);
  c.at_least("fb_threshold", s.fb_threshold, 0.0);
  c.within("coarse_match_below", s.coarse_match_below, 0.0, 1.0);
  c.within("coarse_match_reach", s.coarse_match_reach, 0.0, kMaxPx);
  c.positive("ransac_threshold", s.ransac_threshold, kMaxPx);
  c.within("feature_band", s.feature_band, 0.0, kMaxPx);
  c.within("local_radius", s.local_radius, 0.0, kMaxWeight);
  c.within("search_range", s.search_range, 0.0, kMaxPx);
  c.within("search_refine_range", s.search_refine_range, 0.0, kMaxPx);
  c.within("search_refine_passes", s.search_refine_passes, 0.0, 100.0);
  c.within("search_edge_weight", s.search_edge_weight, 0.0, kMaxWeight);
  c.positive("search_edge_contrast", s.search_edge_contrast, kMaxWeight);
  c.within("search_prior_weight", s.search_prior_weight, 0.0, kMaxWeight);
  c.within("search_smoothness", s.search_smoothness, 0.0, kMaxWeight);
  c.within("search_depth", s.search_depth, 0.0, kMaxPx);
  c.within("colour_band", s.colour_band, 0.0, kMaxPx);
  c.within("background_update", s.background_update, 0.0, 1.0);
  c.within("grow_reach", s.grow_reach, 0.0, 10.0);  // a share of the contour's box diagonal
  c.finite("grow_threshold", s.grow_threshold);
  c.within("grow_min_area", s.grow_min_area, 0.0, 1.0);
  c.within("reacquire_ratio", s.reacquire_ratio, 0.0, 1.0);
  c.within("segment_band", s.segment_band, 0.0, kMaxPx);
  c.within("grabcut_iterations", s.grabcut_iterations, 0.0, 100.0);
  c.within("segment_max_pixels", s.segment_max_pixels, 0.0, 1e9);
  c.within("spacing_weight", s.spacing_weight, 0.0, kMaxWeight);
  c.within("even_spacing", s.even_spacing, 0.0, 1.0);
  c.within("segment_tolerance", s.segment_tolerance, 0.0, kMaxPx);
  c.within("min_agreement", s.min_agreement, 0.0, 1.0);
  validate_snake_settings(s.snake_settings, what + "snake_settings.");
}

}  // namespace cmocap
