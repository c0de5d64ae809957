#include "cmocap/tracking/sweep.hpp"

#include <algorithm>
#include <exception>
#include <opencv2/core/utility.hpp>

#include "cmocap/core/errors.hpp"

namespace cmocap {

namespace {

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

}  // namespace

Sweep::Sweep(FrameProvider& frames, int direction, std::vector<Leg> legs)
    : frames_(frames), dir_(direction >= 0 ? 1 : -1), legs_(std::move(legs)), shared_(frames) {
  if (legs_.empty()) throw InvalidArgument("sweep: no contours to track");
  frame_ = legs_.front().first;
  end_ = legs_.front().last;
  for (const Leg& leg : legs_) {
    if ((leg.last - leg.first) * dir_ < 0 || !leg.anchors.count(leg.first))
      throw InvalidArgument("sweep: a leg must start at an anchor and run in the sweep's direction");
    frame_ = dir_ > 0 ? std::min(frame_, leg.first) : std::max(frame_, leg.first);
    end_ = dir_ > 0 ? std::max(end_, leg.last) : std::min(end_, leg.last);
    runs_.emplace_back(leg.closed, leg.settings);
  }
  SharedFrame& here = shared_.get(frame_);
  for (size_t i = 0; i < legs_.size(); ++i)
    if (legs_[i].first == frame_) restart_run(runs_[i], here, legs_[i].anchors.at(frame_));
}

bool Sweep::covers(const Leg& leg, int frame) const {
  return (frame - leg.first) * dir_ >= 0 && (leg.last - frame) * dir_ >= 0;
}

bool Sweep::in_frame(size_t i) const { return covers(legs_.at(i), frame_); }

void Sweep::restart(size_t i, const Points& points) {
  if (!in_frame(i)) throw InvalidArgument("sweep: contour " + std::to_string(i) + " is not tracked in this frame");
  validate_contour(points, runs_[i].closed, "contour");
  if (points.size() != runs_[i].current.size() && !runs_[i].current.empty())
    throw InvalidArgument("contour has " + std::to_string(points.size()) + " points, the tracked one " +
                          std::to_string(runs_[i].current.size()));
  restart_run(runs_[i], shared_.get(frame_), points);
}

std::vector<std::optional<TrackedFrame>> Sweep::advance() {
  std::vector<std::optional<TrackedFrame>> out(legs_.size());
  if (done()) return out;
  const int from = frame_, to = frame_ + dir_;
  SharedFrame& a = shared_.get(from);
  SharedFrame& b = shared_.get(to, from);
  // Frame-level work first, once, before the contours run in parallel: the pyramids they need.
  for (size_t i = 0; i < legs_.size(); ++i)
    if (covers(legs_[i], to) && legs_[i].first != to && legs_[i].settings.predict_motion && !legs_[i].anchors.count(to)) {
      a.pyramid(legs_[i].settings.lk_window, legs_[i].settings.lk_levels);
      b.pyramid(legs_[i].settings.lk_window, legs_[i].settings.lk_levels);
    }
  std::vector<size_t> active;
  for (size_t i = 0; i < legs_.size(); ++i)
    if (covers(legs_[i], to)) active.push_back(i);
  parallel(active.size(), [&](size_t k) {
    const size_t i = active[k];
    const auto anchor = legs_[i].anchors.find(to);
    if (anchor != legs_[i].anchors.end()) {
      restart_run(runs_[i], b, anchor->second);
      out[i] = TrackedFrame{to, anchor->second, 1.0, outside_image(anchor->second, b.grey().size())};
    } else {
      out[i] = step_run(runs_[i], a, b);
    }
  });
  frame_ = to;
  return out;
}

}  // namespace cmocap
