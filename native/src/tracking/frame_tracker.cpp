#include "cmocap/tracking/frame_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/key_direction.hpp"
#include "cmocap/tracking/sweep.hpp"
#include "cmocap/tracking/tracker.hpp"

namespace cmocap {

namespace {

void check_frame(const FrameProvider& frames, int index, const std::string& what) {
  if (index < 0 || index >= frames.frame_count())
    throw OutOfRange(what + " frame " + std::to_string(index) + " is outside the clip's frames 0.." +
                     std::to_string(frames.frame_count() - 1));
}

// +1 for a contour tracked forward, -1 backward.
int direction(const ContourTrack& c) { return c.end >= c.start ? 1 : -1; }

void check_contour(const FrameProvider& frames, const ContourTrack& c, const std::string& prefix) {
  check_frame(frames, c.start, prefix + "start");
  check_frame(frames, c.end, prefix + "end");
  validate_contour(c.points, c.closed, (prefix + "contour").c_str());
  validate_settings(c.settings, prefix + "settings.");
  const int dir = direction(c);
  for (const auto& [frame, key] : c.keys) {
    check_frame(frames, frame, prefix + "key");
    if ((frame - c.start) * dir < 0 || (frame - c.end) * dir > 0)
      throw InvalidArgument(prefix + "key frame " + std::to_string(frame) + " is outside the tracked range " +
                            std::to_string(c.start) + ".." + std::to_string(c.end));
    const std::string what = prefix + "key at frame " + std::to_string(frame);
    validate_contour(key, c.closed, what.c_str());
    if (key.size() != c.points.size())
      throw InvalidArgument(what + " has " + std::to_string(key.size()) + " points, the start contour " +
                            std::to_string(c.points.size()));
  }
}

// Contour k's `follow`: -1, or another contour that follows none.
template <typename Contours>
void check_follow(const Contours& contours, size_t k, int follow) {
  if (follow < 0) return;
  const std::string who = "contour " + std::to_string(k);
  if (static_cast<size_t>(follow) >= contours.size())
    throw InvalidArgument(who + " follows contour " + std::to_string(follow) + ", but there are only " +
                          std::to_string(contours.size()));
  if (static_cast<size_t>(follow) == k) throw InvalidArgument(who + " follows itself");
  if (contours[static_cast<size_t>(follow)].follow >= 0)
    throw InvalidArgument(who + " follows contour " + std::to_string(follow) + ", which itself follows contour " +
                          std::to_string(contours[static_cast<size_t>(follow)].follow) +
                          ": a followed contour must be tracked on its own");
}

// Each leg's follow, from contour indices to positions among the legs of one sweep (`contour_of[j]` is leg
// j's contour): -1 where the followed contour has no leg in that sweep.
void follow_in_sweep(std::vector<Leg>& legs, const std::vector<size_t>& contour_of, const std::vector<ContourTrack>& contours) {
  for (size_t j = 0; j < legs.size(); ++j) {
    const int parent = contours[contour_of[j]].follow;
    const auto at = std::find(contour_of.begin(), contour_of.end(), static_cast<size_t>(parent));
    legs[j].follow = parent >= 0 && at != contour_of.end() ? static_cast<int>(at - contour_of.begin()) : -1;
  }
}

// A leg's results by frame, filled as its sweep passes.
struct LegResults {
  int first = 0;
  std::vector<TrackedFrame> frames;  // index |frame - first|; entry 0 unused
  int reached = 0;                   // frames after `first` tracked so far
  TrackedFrame& at(int frame) { return frames[static_cast<size_t>(std::abs(frame - first))]; }
};

// Runs `read` (work that reads frames); returns false when a frame could not be read (OutOfRange: past a
// clip's last decodable frame; IoError: an unreadable image) and `unread` is given: then it holds the error.
template <typename Read>
bool reading(const Read& read, std::exception_ptr* unread) {
  const auto keep = [unread] {  // (in a handler: `throw;` rethrows what it caught)
    if (!unread) throw;
    *unread = std::current_exception();
  };
  try {
    read();
    return true;
  } catch (const OutOfRange&) {
    keep();
  } catch (const IoError&) {
    keep();
  }
  return false;
}

// Tracks the legs through their frames, counting each leg's frame into `done` and asking `progress` after
// every frame. Returns false when progress said stop, or when a frame could not be read and `unread` is given
// (reading); the legs' results so far are kept.
bool run_sweep(FrameProvider& frames, int dir, std::vector<Leg> legs, std::vector<LegResults*> results,
               const TrackProgress& progress, long& done, long total, std::exception_ptr* unread) {
  if (legs.empty()) return true;
  for (size_t i = 0; i < legs.size(); ++i) results[i]->frames.resize(static_cast<size_t>(std::abs(legs[i].last - legs[i].first)) + 1);
  std::unique_ptr<Sweep> sweep;  // (its start reads the frames its legs start in)
  if (!reading([&] { sweep = std::make_unique<Sweep>(frames, dir, std::move(legs)); }, unread)) return false;
  while (!sweep->done()) {
    std::vector<std::optional<TrackedFrame>> step;
    if (!reading([&] { step = sweep->advance(); }, unread)) return false;
    for (size_t i = 0; i < step.size(); ++i)
      if (step[i] && step[i]->frame != results[i]->first) {  // a leg starting after the sweep is given its start
        LegResults& r = *results[i];
        r.frames[static_cast<size_t>(std::abs(step[i]->frame - r.first))] = std::move(*step[i]);
        ++r.reached, ++done;
      }
    if (progress && !progress(done, total)) return false;
  }
  return true;
}

// A contour's anchors (its start and keys) and their frames in tracking order.
struct ContourPlan {
  std::map<int, Points> anchors;
  std::vector<int> keys;
};

ContourPlan plan(const ContourTrack& c) {
  ContourPlan p;
  p.anchors = {{c.start, c.points}};
  for (const auto& [frame, key] : c.keys)
    if (frame != c.start) p.anchors.emplace(frame, key);
  for (const auto& a : p.anchors) p.keys.push_back(a.first);
  if (direction(c) < 0) std::reverse(p.keys.begin(), p.keys.end());
  return p;
}

// A contour's frames tracked so far, in tracking order: its start, then the frames its leg forward reached.
std::vector<TrackedFrame> reached_frames(const ContourTrack& c, LegResults& forward, cv::Size size) {
  std::vector<TrackedFrame> out{{c.start, c.points, 1.0, outside_image(c.points, size)}};
  const int dir = direction(c);
  for (int f = c.start + dir, n_done = 0; n_done < forward.reached; f += dir, ++n_done) out.push_back(forward.at(f));
  return out;
}

// Whether contour k follows none, or can follow the one it follows in the sweeps they share: the same
// direction, and that one tracked back over every frame k is tracked back over (from k's last key to its
// start), if k has keys.
bool follows_in_shared_sweeps(const std::vector<ContourTrack>& contours, const std::vector<ContourPlan>& plans, size_t k) {
  if (contours[k].follow < 0) return true;
  const auto p = static_cast<size_t>(contours[k].follow);
  const int dir = direction(contours[k]);
  if (dir != direction(contours[p])) return false;
  if (plans[k].keys.size() == 1) return true;
  return plans[p].keys.size() > 1 && (plans[p].keys.back() - plans[k].keys.back()) * dir >= 0 &&
         (contours[k].start - contours[p].start) * dir >= 0;
}

// Tracks the contours `chosen`. Each contour with keys: first a leg back from its last key to its start, then
// the leg forward from its start through every key to its end. Between two keys the leg forward is guided by
// the leg back: each step's prediction is moved towards where the leg back had the contour, by closeness in
// time to the later key, and then refined in that frame. A frame between keys so gets one contour on the
// boundary, not the average of two (which cuts across wherever they disagree), and one key hands over to the
// next gradually. Legs of one direction and pass share a sweep; a follower follows the contour it follows
// there, or is carried by `carriers[k]` (that contour's frames tracked before) when given. Returns false when
// progress said stop or a frame could not be read (run_sweep).
bool track_stage(FrameProvider& frames, const std::vector<ContourTrack>& contours, const std::vector<ContourPlan>& plans,
                 const std::vector<size_t>& chosen, const std::vector<std::map<int, TrackedFrame>>& carriers,
                 std::vector<LegResults>& forward, std::vector<LegResults>& backward, const TrackProgress& progress,
                 long& done, long total, std::exception_ptr* unread) {
  std::map<int, std::pair<std::vector<Leg>, std::vector<LegResults*>>> back, ahead;
  std::map<int, std::vector<size_t>> back_contours, ahead_contours;  // per sweep, each leg's contour
  for (size_t k : chosen) {
    const ContourTrack& c = contours[k];
    const int dir = direction(c);
    if (plans[k].keys.size() > 1) {
      const int last_key = plans[k].keys.back();
      backward[k].first = last_key;
      back[-dir].first.push_back({last_key, c.start, plans[k].anchors, c.closed, c.settings, {}, -1, carriers[k]});
      back[-dir].second.push_back(&backward[k]);
      back_contours[-dir].push_back(k);
    }
  }
  bool going = true;
  for (auto& [dir, sweep] : back) follow_in_sweep(sweep.first, back_contours[dir], contours);
  for (auto& [dir, sweep] : back)
    if (going) going = run_sweep(frames, dir, std::move(sweep.first), std::move(sweep.second), progress, done, total, unread);
  if (!going) return false;  // (stopped while tracking back: not every leg back has results)

  for (size_t k : chosen) {
    const ContourTrack& c = contours[k];
    const int dir = direction(c);
    std::map<int, StepGuide> guides;
    const std::vector<int>& keys = plans[k].keys;
    // A pull of 1 / (frames left to the later key + 1) at each step: compounded, the later key's share grows
    // in proportion to time (a tenth after the first of ten steps, half half way).
    for (size_t j = 0; j + 1 < keys.size(); ++j)
      for (int f = keys[j] + dir; f != keys[j + 1]; f += dir)
        guides[f] = {std::move(backward[k].at(f).points), 1.0 / (std::abs(keys[j + 1] - f) + 1)};
    forward[k].first = c.start;
    ahead[dir].first.push_back({c.start, c.end, plans[k].anchors, c.closed, c.settings, std::move(guides), -1, carriers[k]});
    ahead[dir].second.push_back(&forward[k]);
    ahead_contours[dir].push_back(k);
  }
  for (auto& [dir, sweep] : ahead) follow_in_sweep(sweep.first, ahead_contours[dir], contours);
  for (auto& [dir, sweep] : ahead)
    if (going) going = run_sweep(frames, dir, std::move(sweep.first), std::move(sweep.second), progress, done, total, unread);
  return going;
}

}  // namespace

FrameTracker::FrameTracker(FrameProvider& frames, int start, int end, std::vector<Contour> contours)
    : start_(start), end_(end), count_(contours.size()), frame_size_(frames.frame_size()) {
  check_frame(frames, start, "start");
  check_frame(frames, end, "end");
  if (contours.empty()) throw InvalidArgument("frame tracker: no contours");
  std::vector<Leg> legs;
  for (size_t i = 0; i < contours.size(); ++i) {
    validate_contour(contours[i].points, contours[i].closed, ("contour " + std::to_string(i)).c_str());
    validate_settings(contours[i].settings, "contour " + std::to_string(i) + ": settings.");
    check_follow(contours, i, contours[i].follow);
    closed_.push_back(contours[i].closed);
    subdivisions_.push_back(
        tracking_subdivision({&contours[i].points}, contours[i].closed, contours[i].settings, frame_size_));
    legs.push_back({start, end, {{start, subdivisions_.back().apply(contours[i].points)}}, contours[i].closed,
                    contours[i].settings, {}, contours[i].follow, {}});
  }
  sweep_ = std::make_unique<Sweep>(frames, end >= start ? 1 : -1, std::move(legs));
}

FrameTracker::~FrameTracker() = default;

int FrameTracker::frame() const { return sweep_->frame(); }
bool FrameTracker::done() const { return sweep_->done(); }

std::vector<TrackedFrame> FrameTracker::advance() {
  if (done())
    throw OutOfRange("frame tracker: already at the end frame " + std::to_string(end_));
  std::vector<std::optional<TrackedFrame>> step = sweep_->advance();
  std::vector<TrackedFrame> out;
  out.reserve(step.size());
  // As the caller gets them: on the image (the start is an anchor: its frame is never stepped into).
  for (size_t i = 0; i < step.size(); ++i)
    out.push_back(on_image(given_points(subdivisions_[i], std::move(*step[i])), frame_size_));
  return out;
}

void FrameTracker::set_points(size_t i, const Points& points) {
  if (i >= count_) throw OutOfRange("frame tracker: no contour " + std::to_string(i) + " (has " + std::to_string(count_) + ")");
  const Subdivision& sub = subdivisions_[i];
  if (points.size() != sub.given_size())
    throw InvalidArgument("contour has " + std::to_string(points.size()) + " points, the tracked one " +
                          std::to_string(sub.given_size()));
  // (restart validates them: NaN stays NaN through both)
  sweep_->restart(i, sub.apply(directed_like(points, this->points(i), closed_[i])));
}

Points FrameTracker::points(size_t i) const {
  if (i >= count_) throw OutOfRange("frame tracker: no contour " + std::to_string(i) + " (has " + std::to_string(count_) + ")");
  return subdivisions_[i].pick(sweep_->points(i));
}

namespace {

// c's keys numbered as the contour tracked into each is (directed_like). A key that looks numbered otherwise
// than the contour or key before it (the other way round, from another start) is compared with that contour
// tracked into the key's frame, since tracking keeps its numbering except where it lost the object and
// numbered it anew (a post splitting the region): then the key follows the tracking, and only a key drawn
// anew is numbered again. That tracking asks `going_on` after every frame; returns false when it said stop or
// a frame could not be read (`unread` as track_contours'; the keys checked so far are numbered).
bool direct_keys(FrameProvider& frames, ContourTrack& c, const std::function<bool()>& going_on, std::exception_ptr* unread) {
  std::vector<std::pair<const int, Points>*> in_order;  // in tracking order
  for (auto& key : c.keys) in_order.push_back(&key);
  if (direction(c) < 0) std::reverse(in_order.begin(), in_order.end());
  const Points* before = &c.points;
  int before_frame = c.start;
  for (auto* key : in_order) {
    if (directed_like(key->second, *before, c.closed) != key->second) {
      const std::vector<TrackedFrame> into = track_range(frames, before_frame, key->first, *before, {}, c.closed,
                                                         c.settings, [&](long, long) { return going_on(); }, unread);
      if (into.back().frame != key->first) return false;
      key->second = directed_like(key->second, into.back().points, c.closed);
    }
    before = &key->second, before_frame = key->first;
  }
  return true;
}

// The contour-frames tracking `contours` takes, known before any leg is made: the legs back from each one's
// last key to its start, and the legs forward from its start to its end.
long frames_to_track(const std::vector<ContourTrack>& contours) {
  long total = 0;
  for (const ContourTrack& c : contours) {
    int last_key = c.start;
    for (const auto& key : c.keys)
      if ((key.first - last_key) * direction(c) > 0) last_key = key.first;
    total += std::abs(last_key - c.start) + std::abs(c.end - c.start);
  }
  return total;
}

// track_contours of valid contours.
std::vector<std::vector<TrackedFrame>> track_valid(FrameProvider& frames, const std::vector<ContourTrack>& contours,
                                                   const TrackProgress& progress, std::exception_ptr* unread) {
  const size_t n = contours.size();
  std::vector<ContourPlan> plans;
  for (const ContourTrack& c : contours) plans.push_back(plan(c));
  long total = frames_to_track(contours), done = 0;

  // Followers are carried along by the followed contour in the sweeps they share. One that could not be
  // (another direction, or keys of its own where the followed contour has none, so that its legs back have
  // nothing to follow) is tracked after the others, carried along by the followed contour's final frames.
  std::vector<size_t> first, later;
  for (size_t k = 0; k < n; ++k) (follows_in_shared_sweeps(contours, plans, k) ? first : later).push_back(k);
  std::vector<LegResults> forward(n), backward(n);
  std::vector<std::map<int, TrackedFrame>> carriers(n);
  bool going = track_stage(frames, contours, plans, first, carriers, forward, backward, progress, done, total, unread);
  if (going && !later.empty()) {
    for (size_t k : later) {
      const auto parent = static_cast<size_t>(contours[k].follow);
      for (TrackedFrame& f : reached_frames(contours[parent], forward[parent], frames.frame_size()))
        carriers[k].emplace(f.frame, std::move(f));
    }
    going = track_stage(frames, contours, plans, later, carriers, forward, backward, progress, done, total, unread);
  }

  // (Stopped early: the frames each leg forward reached.) Tracked frames as the caller gets them, on the image.
  std::vector<std::vector<TrackedFrame>> out;
  for (size_t k = 0; k < n; ++k) {
    out.push_back(reached_frames(contours[k], forward[k], frames.frame_size()));
    for (TrackedFrame& f : out.back())
      if (!plans[k].anchors.count(f.frame)) f = on_image(std::move(f), frames.frame_size());
  }
  return out;
}

}  // namespace

std::vector<std::vector<TrackedFrame>> track_contours(FrameProvider& frames, const std::vector<ContourTrack>& contours,
                                                      const TrackProgress& progress, std::exception_ptr* unread) {
  for (size_t k = 0; k < contours.size(); ++k) {
    check_contour(frames, contours[k], contours.size() > 1 ? "contour " + std::to_string(k) + ": " : "");
    check_follow(contours, k, contours[k].follow);
  }
  // Keys numbered as the contour (drawn backwards or anew: direct_keys); then tracked with points added
  // between those too far apart, and returned with the contours' own. Stopped while checking the keys (or a
  // frame there unread): nothing is tracked yet, and each contour's result is its start alone.
  std::vector<ContourTrack> subdivided = contours;
  const long total = frames_to_track(contours);
  const auto going_on = [&] { return !progress || progress(0, total); };
  for (ContourTrack& c : subdivided)
    if (!direct_keys(frames, c, going_on, unread)) {
      std::vector<std::vector<TrackedFrame>> starts;
      LegResults none;
      for (const ContourTrack& s : contours) starts.push_back(reached_frames(s, none, frames.frame_size()));
      return starts;
    }
  std::vector<Subdivision> subs;
  for (ContourTrack& c : subdivided) {
    std::vector<const Points*> versions{&c.points};
    for (const auto& key : c.keys) versions.push_back(&key.second);
    subs.push_back(tracking_subdivision(versions, c.closed, c.settings, frames.frame_size()));
    c.points = subs.back().apply(c.points);
    for (auto& key : c.keys) key.second = subs.back().apply(key.second);
  }
  std::vector<std::vector<TrackedFrame>> out = track_valid(frames, subdivided, progress, unread);
  for (size_t k = 0; k < out.size(); ++k)
    for (TrackedFrame& f : out[k]) f = given_points(subs[k], std::move(f));
  return out;
}

}  // namespace cmocap
