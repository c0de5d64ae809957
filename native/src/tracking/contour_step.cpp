#include "cmocap/tracking/contour_step.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "cmocap/contours/propagate.hpp"
#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/confidence.hpp"
#include "cmocap/tracking/motion.hpp"
#include "cmocap/tracking/reacquire.hpp"
#include "cmocap/tracking/region_growth.hpp"

namespace cmocap {

namespace {

// Gains within this share of 1 are left as they are: chained frame to frame, each channel's estimate drifts by
// up to 2 % over the DAVIS clip in steady light (its median ratios are quantised to about 0.5 %; a post passing
// or a zoom shifts them), and undoing such a drift only perturbs the tracking (docs/benchmarks.md, "Colour
// balance").
constexpr double kGainTolerance = 0.025;

// A point within this many px of the image's edge (and not beyond it) lies where the frame cuts the object off.
constexpr double kOnEdge = 1.0;
// An edge point's pixels: those within this many px of it. The object still crosses the edge there while most
// of them are not clearly the surroundings' colours (a log ratio below this, nats: the growth's threshold the
// other way round).
constexpr int kEdgeReach = 2;
constexpr float kNotSurroundings = 1.0f;

// Whether the object may still cross the frame's edge at `p`, a place on it: most of the frame's pixels near
// it are not clearly the surroundings' by `colours`.
bool object_at_edge(const cv::Mat& bgr, glm::dvec2 p, const LogRatioTable& colours, int reach) {
  const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, bgr.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, bgr.rows - 1);
  const cv::Rect near =
      cv::Rect(x - reach, y - reach, 2 * reach + 1, 2 * reach + 1) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  int object = 0;
  for (int v = near.y; v < near.y + near.height; ++v)
    for (int u = near.x; u < near.x + near.width; ++u) object += colours.at(bgr.at<cv::Vec3b>(v, u)) < kNotSurroundings;
  return 2 * object > near.area();
}

// A contour point on the image's edge (in `before`, at the step's start) is where the frame cuts the object
// off, not a place on its outline: the object's motion would carry it into the frame, away from the parts
// coming in across the edge. While the frame's pixels there are not clearly the surroundings', its predicted
// place in `guess` stays on that edge (moving along it with the object), and the refinement takes it from
// there. Points that the motion takes out of the frame keep their place (the object leaving it).
void keep_on_edge(Points& guess, const Points& before, const SharedFrame& frame, const LogRatioTable& colours) {
  if (colours.empty() || guess.size() != before.size()) return;
  const cv::Mat& bgr = frame.bgr();
  // The clip's outermost pixel centres in working px (a clip scaled up has them inside the working image's
  // outermost pixels; the clip's size is the working size over the factor), the band within kOnEdge px of
  // them and the colours' reach (px of the clip or of the working image, whichever are larger).
  const WorkingScale& scale = frame.scale();
  const glm::dvec2 first = scale.to_working(glm::dvec2(0.0)),
                   last = scale.to_working(glm::dvec2(std::round(scale.size.width / scale.sx) - 1.0,
                                                      std::round(scale.size.height / scale.sy) - 1.0));
  const double left = std::max(0.0, first.x), top = std::max(0.0, first.y);
  const double right = std::min(bgr.cols - 1.0, last.x), bottom = std::min(bgr.rows - 1.0, last.y);
  const double band_x = kOnEdge * std::max(1.0, scale.sx), band_y = kOnEdge * std::max(1.0, scale.sy);
  const int reach = static_cast<int>(std::lround(kEdgeReach * std::max({1.0, scale.sx, scale.sy})));
  for (size_t i = 0; i < guess.size(); ++i) {
    const glm::dvec2 b = before[i];
    if (b.x < -0.5 || b.y < -0.5 || b.x > bgr.cols - 0.5 || b.y > bgr.rows - 0.5) continue;
    glm::dvec2 kept = guess[i];
    if (b.x < left + band_x) kept.x = std::min(kept.x, left);
    if (b.x > right - band_x) kept.x = std::max(kept.x, right);
    if (b.y < top + band_y) kept.y = std::min(kept.y, top);
    if (b.y > bottom - band_y) kept.y = std::max(kept.y, bottom);
    if (kept != guess[i] && object_at_edge(bgr, kept, colours, reach)) guess[i] = kept;
  }
}

// Whether the closed contour `after` runs the other way round from `before` (their signed areas' signs differ).
bool turned_inside_out(const Points& before, const Points& after) {
  const double a = signed_area(before), b = signed_area(after);
  return (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0);
}

}  // namespace

bool follows_brightness(bool closed, const TrackSettings& s) { return closed && s.segment && s.follow_brightness; }

void restart_run(ContourRun& run, SharedFrame& frame, const Points& points) {
  run.current = points;
  run.before.clear();
  run.gain = Gains();
  // The colours of the key before, when this restart is a key reached while tracking (or a correction).
  const AppearanceModel earlier = std::move(run.model);
  const AppearanceModel* known = earlier.colours.empty() ? nullptr : &earlier;
  run.model = run.closed && run.settings.segment ? learn_appearance(frame.bgr(), points, run.settings, known) : AppearanceModel{};
  run.sides = run.closed ? SideColours{} : side_colours(frame.bgr(), points, false);
  if (run.closed && run.settings.segment && !run.settings.graph_cut) {
    // Parts the given contour left out, found by its own colours; then the colours of what it now encloses.
    const Growth g = grow_region(frame.bgr(), points, run.model.object_ratio, run.settings);
    if (g.grown > 0.0) {
      run.current = g.points;
      run.model = learn_appearance(frame.bgr(), g.points, run.settings, known);
    }
  }
  run.whole = run.current;
  run.whole_age = 0;
  run.predicted_area = std::abs(signed_area(run.current));
  run.shares = arc_shares(run.current, run.closed);
  const int n = static_cast<int>(points.size());
  if (run.settings.snake && !run.snake.fits(n, run.closed)) run.snake = SnakeSystem(n, run.closed, run.settings.snake_settings);
}

TrackedFrame step_run(ContourRun& run, SharedFrame& from, SharedFrame& to, const std::vector<cv::Point2f>* corners,
                      const StepGuide* guide, const GivenMotion* given) {
  const TrackSettings& s = run.settings;
  const Points& at_from = run.current;
  const bool closed = run.closed;

  // 1. Motion prediction (constant velocity when it is off or finds nothing to track).
  Points guess = run.before.size() == at_from.size() ? extrapolate_contour(run.before, 0, at_from, 1, 2) : at_from;
  double motion = 0.0, agreement = 1.0, fit = 0.0;
  const bool predicts = s.predict_motion || given;
  if (given) {
    if (!run.whole.empty()) run.whole = carried_along(at_from, given->points, run.whole);
    guess = resample_at(given->points, closed, run.shares);
    motion = std::clamp(given->support, 0.0, 1.0);
  } else if (s.predict_motion) {
    const MotionEstimate est = predict_motion(from, to, at_from, closed, s, corners);
    if (!est.global.empty() && !run.whole.empty()) run.whole = apply_motion(est.global, run.whole);
    if (est.tracked > 0) {
      guess = est.points;
      motion = std::min(1.0, est.tracked / 20.0) * est.inliers / std::max(1, est.tracked);
    }
  }
  // A collapsing contour's points (a post splitting the region), extrapolated or each moved by the corners
  // near it, can cross over: it would run the other way round from then on, every point numbered from the
  // far side. Its prediction is then the remembered whole contour (moved on by the global motion, numbered
  // as it was), for the refinement to find the parts again (docs/benchmarks.md, "A contour collapsing where
  // a post split it"); else it stays where it is. (The area its motion gives it is then not changed by the
  // step: the remembered contour's jump back to its size is no motion.)
  const bool inside_out = closed && turned_inside_out(at_from, guess);
  if (inside_out)
    guess = run.whole.size() == guess.size() && !turned_inside_out(at_from, run.whole) ? run.whole : at_from;

  if (guide && guide->points.size() == guess.size()) {
    const double w = std::clamp(guide->weight, 0.0, 1.0);
    for (size_t i = 0; i < guess.size(); ++i) guess[i] = (1.0 - w) * guess[i] + w * guide->points[i];
  }

  if (closed && !inside_out) {
    const double before = std::abs(signed_area(at_from)), predicted = std::abs(signed_area(guess));
    if (before > 0.0) run.predicted_area *= predicted / before;
  }

  // 2. Appearance refinement onto the object boundary (closed contours).
  LogRatioTable adjusted;  // the key's colours in this frame's brightness, when it changed
  const LogRatioTable* object_ratio = &run.model.object_ratio;
  if (closed && s.segment) {
    // The brightness since the key, followed from frame to frame (kept within a factor of 4).
    if (follows_brightness(closed, s)) run.gain = (run.gain * to.gain_from(from)).clamped(0.25, 4.0);
    const Gains gain = run.gain.farthest_from_one() > kGainTolerance ? run.gain : Gains();
    if (gain != Gains()) adjusted = run.model.object_ratio, adjusted.set_gain(gain), object_ratio = &adjusted;
    if (!given) keep_on_edge(guess, at_from, to, *object_ratio);  // where the frame cuts the object off
    const Refinement r = refine_by_segmentation(to.bgr(), guess, run.model, s, gain);
    agreement = r.ok ? r.agreement : 0.0;
    if (r.ok) guess = r.points;
    if (r.ok && s.grow_every_frame) guess = grow_region(to.bgr(), guess, *object_ratio, s).points;
    if (r.ok && s.reacquire_ratio > 0.0 && run.whole.size() == guess.size()) {
      // Occluders: a region much smaller than the remembered one lost parts behind something in front. The
      // remembered contour is replaced only by one as large (within 2 %), so that parts an occluder covers a
      // little more each frame stay remembered (its global motion follows the object's scale).
      const double now = std::abs(signed_area(guess)), remembered = std::abs(signed_area(run.whole));
      const bool stale = s.reacquire_frames > 0 && ++run.whole_age > s.reacquire_frames;
      if (now >= 0.98 * remembered || stale)
        run.whole = guess, run.whole_age = 0;
      else if (now < s.reacquire_ratio * remembered)
        guess = reacquire_parts(to.bgr(), guess, run.whole, *object_ratio, s).points;
    }
  }

  // 3. The snake, on the frame's shared edge map.
  const SnakeSettings& snake_settings = s.snake_settings;
  const TiledMap& edges = to.edge_map(snake_settings.edge_sigma, snake_settings.edge_contrast);
  if (s.snake) guess = relax_snake(guess, closed, edges, snake_settings, run.snake);
  // By the key's colours, where the contour ended up: one that took in an occluder or lost a part has
  // surroundings' colours inside or object colours outside there.
  const bool has_colours = closed && s.segment && !object_ratio->empty();  // not with GrabCut (graph_cut)
  if (has_colours) fit = colour_fit(to.bgr(), guess, *object_ratio);

  TrackedFrame out;
  out.frame = to.index();
  out.points = guess;
  const double support = edge_support(edges, guess);
  double c = 0.0;
  if (closed) {
    c = s.segment ? 0.35 * motion + 0.4 * agreement + 0.25 * support : 0.6 * motion + 0.4 * support;
    if (!predicts) c = support;
    // The colours across the contour flag most of the frames where it went wrong (docs/benchmarks.md,
    // "Confidence").
    if (has_colours) c = 0.5 * c + 0.5 * fit;
    // A region grown or shrunk where its motion did not make it (a look-alike taken in): docs/benchmarks.md,
    // "A look-alike beside the subject".
    c *= 0.4 + 0.6 * area_consistency(std::abs(signed_area(guess)), run.predicted_area);
  } else {
    // Edges and static background corners stay strong where an open contour slipped onto another edge; the
    // colours either side do not (docs/benchmarks.md, open contours over parts).
    const double sides = side_similarity(run.sides, side_colours(to.bgr(), guess, false));
    c = 0.7 * sides + (predicts ? 0.18 * motion + 0.12 * support : 0.3 * support);
  }
  out.confidence = std::clamp(c, 0.0, 1.0);
  out.outside = outside_image(guess, to.grey().size());
  run.before = run.current;
  run.current = guess;
  return out;
}

}  // namespace cmocap
