#include "cmocap/tracking/tracker.hpp"

#include <algorithm>
#include <string>

#include "cmocap/core/errors.hpp"
#include "cmocap/tracking/contour_step.hpp"
#include "cmocap/tracking/frame_tracker.hpp"

namespace cmocap {

std::vector<bool> outside_image(const Points& points, cv::Size size) {
  std::vector<bool> out(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    out[i] = !(points[i].x >= -0.5 && points[i].y >= -0.5 && points[i].x <= size.width - 0.5 &&
               points[i].y <= size.height - 0.5);
  return out;
}

TrackedFrame on_image(TrackedFrame tracked, cv::Size size) {
  for (size_t i = 0; i < tracked.points.size(); ++i)
    if (tracked.outside[i])
      tracked.points[i] = {std::clamp(tracked.points[i].x, 0.0, size.width - 1.0), std::clamp(tracked.points[i].y, 0.0, size.height - 1.0)};
  return tracked;
}

TrackedFrame in_clip(const WorkingScale& scale, TrackedFrame working, cv::Size clip) {
  if (scale.identity()) return working;
  working.points = scale.to_clip(working.points);
  working.outside = outside_image(working.points, clip);
  return working;
}

Subdivision tracking_subdivision(const std::vector<const Points*>& versions, bool closed, const TrackSettings& settings,
                                 cv::Size clip) {
  const WorkingScale scale = working_scale(clip, settings.working_size, settings.min_working_size);
  std::vector<Points> working;
  for (const Points* v : versions) working.push_back(scale.to_working(*v));
  std::vector<const Points*> in_working;
  for (const Points& w : working) in_working.push_back(&w);
  return subdivision_for(in_working, closed, settings.max_spacing);
}

TrackedFrame given_points(const Subdivision& sub, TrackedFrame tracked) {
  tracked.points = sub.pick(tracked.points);
  tracked.outside = sub.pick(tracked.outside);
  return tracked;
}

TrackedFrame track_step(FrameProvider& frames, int from, int to, const Points& at_from, const Points& before,
                        bool closed, const TrackSettings& settings) {
  for (const auto& [index, what] : {std::pair{from, "from"}, std::pair{to, "to"}})
    if (index < 0 || index >= frames.frame_count())
      throw OutOfRange(std::string(what) + " frame " + std::to_string(index) + " is outside the clip's frames 0.." +
                       std::to_string(frames.frame_count() - 1));
  validate_contour(at_from, closed, "contour");
  validate_settings(settings);
  if (!before.empty()) {
    validate_contour(before, closed, "previous contour");
    if (before.size() != at_from.size())
      throw InvalidArgument("previous contour has " + std::to_string(before.size()) + " points, the contour " +
                            std::to_string(at_from.size()));
  }
  std::vector<const Points*> versions{&at_from};
  if (!before.empty()) versions.push_back(&before);
  const Subdivision sub = tracking_subdivision(versions, closed, settings, frames.frame_size());
  const WorkingScale scale = working_scale(frames.frame_size(), settings.working_size, settings.min_working_size);
  SharedFrames shared(frames, scale);
  SharedFrame& a = shared.get(from);
  SharedFrame& b = shared.get(to, from);
  ContourRun run(closed, settings);
  restart_run(run, a, scale.to_working(sub.apply(at_from)));
  if (!before.empty()) run.before = scale.to_working(sub.apply(before));
  return on_image(given_points(sub, in_clip(scale, step_run(run, a, b), frames.frame_size())), frames.frame_size());
}

std::vector<TrackedFrame> track_range(FrameProvider& frames, int start, int end, const Points& at_start,
                                      const std::map<int, Points>& keys, bool closed, const TrackSettings& settings,
                                      const TrackProgress& progress, std::exception_ptr* unread) {
  return track_contours(frames, {ContourTrack{start, end, at_start, keys, closed, settings}}, progress, unread).front();
}

}  // namespace cmocap
