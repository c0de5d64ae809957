#include "cmocap/tracking/sweep.hpp"

#include <algorithm>
#include <exception>
#include <opencv2/core/utility.hpp>

#include "cmocap/contours/propagate.hpp"
#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/motion.hpp"

namespace cmocap {

namespace {

// px around a contour's expected points whose edge-map tiles are computed ahead: most of what its snake reads.
constexpr int kWarmRadius = 8;

// Runs `work(k)` for k in [0, count) across OpenCV's threads and rethrows the first exception here.
template <typename Work>
void parallel(size_t count, const Work& work) {
  std::vector<std::exception_ptr> errors(count);
  cv::parallel_for_(cv::Range(0, static_cast<int>(count)), [&](const cv::Range& r) {
    for (int k = r.start; k < r.end; ++k) try {
        work(static_cast<size_t>(k));
      } catch (...) {
        errors[static_cast<size_t>(k)] = std::current_exception();
      }
  });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Where a contour's points will be if they move as in its last step (step_run's constant-velocity guess).
Points expected_next(const ContourRun& run) {
  return run.before.size() == run.current.size() ? extrapolate_contour(run.before, 0, run.current, 1, 2) : run.current;
}

// Computes the tiles of `map` within kWarmRadius px of `points` (ahead of the reads that need them).
void warm_tiles_near(const TiledMap& map, const Points& points) {
  const cv::Rect frame(0, 0, map.size().width, map.size().height);
  const int r = kWarmRadius;
  for (const glm::dvec2& p : points) {
    const cv::Rect near = cv::Rect(static_cast<int>(p.x) - r, static_cast<int>(p.y) - r, 2 * r + 1, 2 * r + 1) & frame;
    if (!near.empty()) map.for_each_tile(near, [](const cv::Mat&, cv::Rect) {});
  }
}

// What a spare thread computes ahead for one contour stepping into `frame`: the edge tiles near where its
// points are expected, then, if it picks corners there, its corner tiles (taken before the steps, which
// change the contour's run).
struct WarmAhead {
  SharedFrame* frame;
  const TiledMap* edges;
  Points expected;
  bool closed, corners;
  const TrackSettings* settings;
};

}  // namespace

Sweep::Sweep(FrameProvider& frames, int direction, std::vector<Leg> legs)
    : dir_(direction >= 0 ? 1 : -1), clip_size_(frames.frame_size()), legs_(std::move(legs)) {
  if (legs_.empty()) throw InvalidArgument("sweep: no contours to track");
  frame_ = legs_.front().first;
  end_ = legs_.front().last;
  for (const Leg& leg : legs_) {
    if ((leg.last - leg.first) * dir_ < 0 || !leg.anchors.count(leg.first))
      throw InvalidArgument("sweep: a leg must start at an anchor and run in the sweep's direction");
    if (leg.follow >= 0) {
      const auto parent = static_cast<size_t>(leg.follow);
      if (parent >= legs_.size() || &legs_[parent] == &leg)
        throw InvalidArgument("sweep: a leg follows leg " + std::to_string(leg.follow) + ", which is not another leg");
      if (legs_[parent].follow >= 0)
        throw InvalidArgument("sweep: a leg follows leg " + std::to_string(leg.follow) + ", which follows another");
    }
    frame_ = dir_ > 0 ? std::min(frame_, leg.first) : std::max(frame_, leg.first);
    end_ = dir_ > 0 ? std::max(end_, leg.last) : std::min(end_, leg.last);
    runs_.emplace_back(leg.closed, leg.settings);
    scale_.push_back(working_scale(clip_size_, leg.settings.working_size, leg.settings.min_working_size));
    shared_.try_emplace(scale_.back(), frames, scale_.back());
  }
  corners_.resize(legs_.size());
  corners_frame_.assign(legs_.size(), -1);
  given_.resize(legs_.size());
  for (size_t i = 0; i < legs_.size(); ++i)
    if (legs_[i].first == frame_) restart_from(i, frames_of(i).get(frame_), legs_[i].anchors.at(frame_));
}

void Sweep::restart_from(size_t i, SharedFrame& frame, const Points& points) {
  restart_run(runs_[i], frame, scale_[i].to_working(points));
  given_[i] = points;
}

bool Sweep::covers(const Leg& leg, int frame) const {
  return (frame - leg.first) * dir_ >= 0 && (leg.last - frame) * dir_ >= 0;
}

void Sweep::largest_first(std::vector<size_t>& legs) const {
  std::vector<std::pair<double, size_t>> by_area;
  for (size_t i : legs) {
    const Bounds b = bounding_box(runs_.at(i).current);
    by_area.emplace_back(-(b.hi.x - b.lo.x) * (b.hi.y - b.lo.y), i);
  }
  std::stable_sort(by_area.begin(), by_area.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < legs.size(); ++k) legs[k] = by_area[k].second;
}

bool Sweep::carried(size_t i, int to) const {
  const Leg& leg = legs_[i];
  if (leg.anchors.count(to)) return false;
  if (leg.follow >= 0) {
    const Leg& parent = legs_[static_cast<size_t>(leg.follow)];
    return covers(parent, to - dir_) && covers(parent, to);
  }
  return leg.carrier.count(to - dir_) && leg.carrier.count(to);
}

bool Sweep::in_frame(size_t i) const { return covers(legs_.at(i), frame_); }

Points Sweep::points(size_t i) const { return given_.at(i).empty() ? tracked_points(i) : given_[i]; }

Points Sweep::tracked_points(size_t i) const { return scale_.at(i).to_clip(runs_.at(i).current); }

void Sweep::restart(size_t i, const Points& points) {
  if (!in_frame(i)) throw InvalidArgument("sweep: contour " + std::to_string(i) + " is not tracked in this frame");
  validate_contour(points, runs_[i].closed, "contour");
  if (points.size() != runs_[i].current.size() && !runs_[i].current.empty())
    throw InvalidArgument("contour has " + std::to_string(points.size()) + " points, the tracked one " +
                          std::to_string(runs_[i].current.size()));
  restart_from(i, frames_of(i).get(frame_), points);
  corners_frame_[i] = -1;
}

bool Sweep::picks_corners_in(size_t i, int frame) const {
  const int next = frame + dir_;
  return legs_[i].settings.predict_motion && covers(legs_[i], next) && !legs_[i].anchors.count(next) && !carried(i, next);
}

void Sweep::pick_next_corners(size_t i, SharedFrame& frame) {
  corners_frame_[i] = -1;
  if (!picks_corners_in(i, frame.index())) return;
  corners_[i] = motion_corners(frame, runs_[i].current, runs_[i].closed, runs_[i].settings);
  corners_frame_[i] = frame.index();
}

void Sweep::load_ahead(int to, int keep) {
  const int next = to + dir_;
  for (auto& entry : shared_) {
    SharedFrames& shared = entry.second;
    std::vector<size_t> going_on;
    for (size_t i = 0; i < legs_.size(); ++i)
      if (&frames_of(i) == &shared && covers(legs_[i], next)) going_on.push_back(i);
    if (going_on.empty()) continue;
    try {
      SharedFrame& frame = shared.get(next, keep, to);
      for (size_t i : going_on) {  // what the next step into it needs: LK pyramids, the brightness estimate's image
        const TrackSettings& s = legs_[i].settings;
        if (legs_[i].anchors.count(next) || carried(i, next)) continue;
        if (s.predict_motion) frame.pyramid(s.lk_window, s.lk_levels);
        if (follows_brightness(legs_[i].closed, s)) frame.coarse_colour();
      }
    } catch (const std::exception&) {
      // Loaded ahead only to save time: a frame that fails to load fails when the next step asks for it.
    }
  }
}

void Sweep::prepare_motion(SharedFrame& a, SharedFrame& b, const std::vector<size_t>& stepped) {
  // Once for all these contours: the pyramids, while (in parallel) the corners not picked at the end of the
  // step before are picked in frame a (largest contours first), then their LK in one batch per LK setting
  // (each corner once, OpenCV parallel over corners). The pyramids are one task (usually both are built
  // already: a's in the step before, b's while it ran).
  std::vector<size_t> predicting, picking;
  for (size_t i : stepped)
    if (legs_[i].settings.predict_motion && !carried(i, b.index())) {
      predicting.push_back(i);
      if (corners_frame_[i] != a.index()) picking.push_back(i);
    }
  largest_first(picking);
  parallel(picking.size() + 1, [&](size_t k) {
    if (k == 0) {
      for (size_t i : predicting) {
        a.pyramid(legs_[i].settings.lk_window, legs_[i].settings.lk_levels);
        b.pyramid(legs_[i].settings.lk_window, legs_[i].settings.lk_levels);
      }
      return;
    }
    const size_t i = picking[k - 1];
    corners_[i] = motion_corners(a, runs_[i].current, runs_[i].closed, runs_[i].settings);
    corners_frame_[i] = a.index();
  });
  std::map<LkParameters, std::pair<size_t, std::vector<cv::Point2f>>> batches;  // a leg with the settings, corners
  for (size_t i : predicting) {
    const TrackSettings& s = legs_[i].settings;
    auto& batch = batches.try_emplace({s.lk_window, s.lk_levels, s.lk_iterations, s.lk_epsilon}, i, std::vector<cv::Point2f>{}).first->second;
    batch.second.insert(batch.second.end(), corners_[i].begin(), corners_[i].end());
  }
  for (auto& [lk, batch] : batches) {
    std::vector<cv::Point2f>& all = batch.second;
    const auto order = [](cv::Point2f p, cv::Point2f q) { return p.y != q.y ? p.y < q.y : p.x < q.x; };
    std::sort(all.begin(), all.end(), order);
    all.erase(std::unique(all.begin(), all.end()), all.end());
    track_corners(a, b, all, legs_[batch.first].settings);
  }
}

std::vector<std::optional<TrackedFrame>> Sweep::advance() {
  std::vector<std::optional<TrackedFrame>> out(legs_.size());
  if (done()) return out;
  const int from = frame_, to = frame_ + dir_;
  std::vector<size_t> active;
  std::map<WorkingScale, std::vector<size_t>> stepped;  // legs tracked (not anchored) into `to`, by scale
  for (size_t i = 0; i < legs_.size(); ++i)
    if (covers(legs_[i], to)) {
      active.push_back(i);
      std::vector<size_t>& group = stepped[scale_[i]];
      if (!legs_[i].anchors.count(to)) group.push_back(i);
    }

  // Each scale's two frames and its frame-level work, then the contours' own steps, in parallel, beside
  // loading the next frame (the first task, so that it starts at once).
  std::map<WorkingScale, std::pair<SharedFrame*, SharedFrame*>> frames;
  for (const auto& [scale, legs] : stepped) {
    SharedFrames& shared = shared_.at(scale);
    SharedFrame& a = shared.get(from, to);
    SharedFrame& b = shared.get(to, from);
    frames[scale] = {&a, &b};
    prepare_motion(a, b, legs);
  }
  // Followers step after the others, carried along by the motion of the leg each follows.
  std::vector<size_t> leading, following;
  for (size_t i : active) (legs_[i].follow >= 0 && carried(i, to) ? following : leading).push_back(i);
  std::map<size_t, Points> followed_before;  // clip px, at `from`
  for (size_t i : following) {
    const auto parent = static_cast<size_t>(legs_[i].follow);
    followed_before.try_emplace(parent, tracked_points(parent));
  }
  const auto step = [&](size_t i) {
    const auto [a, b] = frames.at(scale_[i]);
    const auto anchor = legs_[i].anchors.find(to);
    if (anchor != legs_[i].anchors.end()) {
      restart_from(i, *b, anchor->second);
      out[i] = TrackedFrame{to, anchor->second, 1.0, outside_image(anchor->second, clip_size_)};
    } else {
      given_[i].clear();
      const auto g = legs_[i].guides.find(to);
      StepGuide guide;
      if (g != legs_[i].guides.end()) guide = {scale_[i].to_working(g->second.points), g->second.weight};
      GivenMotion given;
      const bool follows = carried(i, to);
      if (follows) {  // by the leg it follows, stepped just before, or by its carrier
        const int parent = legs_[i].follow;
        const Points& before = parent >= 0 ? followed_before.at(static_cast<size_t>(parent)) : legs_[i].carrier.at(from).points;
        const TrackedFrame& there = parent >= 0 ? *out[static_cast<size_t>(parent)] : legs_[i].carrier.at(to);
        given = {scale_[i].to_working(carried_along(before, there.points, tracked_points(i))), there.confidence};
      }
      const bool own_motion = legs_[i].settings.predict_motion && !follows;
      out[i] = in_clip(scale_[i],
                       step_run(runs_[i], *a, *b, own_motion ? &corners_[i] : nullptr,
                                g != legs_[i].guides.end() ? &guide : nullptr, follows ? &given : nullptr),
                       clip_size_);
    }
    pick_next_corners(i, *b);
  };
  // Largest contours first: with several threads the last one to finish is then a small one.
  largest_first(leading);
  // With a thread to spare, the loading task also computes map tiles the steps will read: the edge tiles
  // first (the snake reads them mid-step), the corner tiles last (read at the step's end).
  std::vector<WarmAhead> warm;
  if (leading.size() < static_cast<size_t>(std::max(1, cv::getNumThreads())))
    for (size_t i : leading)
      if (!legs_[i].anchors.count(to)) {
        SharedFrame& b = *frames.at(scale_[i]).second;
        const SnakeSettings& snake = legs_[i].settings.snake_settings;
        warm.push_back({&b, &b.edge_map(snake.edge_sigma, snake.edge_contrast), expected_next(runs_[i]), runs_[i].closed,
                        picks_corners_in(i, to), &legs_[i].settings});
      }
  parallel(leading.size() + 1, [&](size_t k) {
    if (k == 0) {
      for (const WarmAhead& w : warm) warm_tiles_near(*w.edges, w.expected);
      load_ahead(to, from);
      for (const WarmAhead& w : warm)
        if (w.corners) warm_motion_corners(*w.frame, w.expected, w.closed, *w.settings);
      return;
    }
    step(leading[k - 1]);
  });
  largest_first(following);
  parallel(following.size(), [&](size_t k) { step(following[k]); });
  frame_ = to;
  return out;
}

}  // namespace cmocap
