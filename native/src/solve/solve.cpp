#include "cmocap/solve/solve.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "cmocap/core/errors.hpp"
#include "cmocap/rig/kinematics.hpp"
#include "cmocap/rig/limits.hpp"
#include "cmocap/rig/supersegments.hpp"
#include "cmocap/solve/key_frames.hpp"
#include "cmocap/solve/least_squares.hpp"
#include "cmocap/solve/placement.hpp"
#include "cmocap/solve/pull.hpp"

namespace cmocap::solve {

Pose pose_at(const Motion& motion, int f) {
  Pose pose;
  pose.root_translation = motion.root_translations[static_cast<size_t>(f)];
  const auto begin = motion.rotations.begin() + static_cast<long>(f) * motion.segment_count;
  pose.rotations.assign(begin, begin + motion.segment_count);
  return pose;
}

void set_pose(Motion& motion, int f, const Pose& pose) {
  motion.root_translations[static_cast<size_t>(f)] = pose.root_translation;
  std::copy(pose.rotations.begin(), pose.rotations.end(),
            motion.rotations.begin() + static_cast<long>(f) * motion.segment_count);
}

void enforce_limits(const RigModel& model, Motion& motion) {
  for (int f = 0; f < motion.frame_count; ++f)
    for (int s = 0; s < motion.segment_count; ++s) {
      glm::dquat& q = motion.rotation(f, s);
      q = glm::normalize(project_to_limit(model.segments[static_cast<size_t>(s)].limit, glm::normalize(q)));
    }
}

Pose solve_frame(const SolveContext& ctx, int frame, const FrameContours& points, const Pose& start,
                 const Pose& prior, const Pose* previous, const SolveSettings& settings, double* rms_px) {
  Pose pose = start;
  if (settings.method == SolveMethod::Pull) {
    const PullReport r = pull_frame(ctx, frame, points, pose, settings.pull);
    if (rms_px) *rms_px = r.rms_px;
  } else if (settings.method == SolveMethod::LeastSquares) {
    const LeastSquaresReport r = least_squares_frame(ctx, frame, points, prior, previous, pose, settings.least_squares);
    if (rms_px) *rms_px = r.rms_px;
  } else {
    ctx.check_frame(points, frame);
    pose = prior;
    if (rms_px) *rms_px = anchor_rms_px(ctx, frame, points, pose);
  }
  return pose;
}

namespace {

// One pass over the clip: frames in time order; each non-key frame starts from the previous solution moved by
// the change in the interpolation (a warm start that keeps what the contours taught the previous frame).
Motion solve_pass(const SolveContext& ctx, const std::vector<int>& key_frames, const Motion& prior, int first_frame,
                  const std::vector<FrameContours>& frames, const SolveSettings& settings, SolveStats* stats) {
  const int count = static_cast<int>(frames.size());
  Motion out = prior;
  if (stats) {
    stats->rms_px.assign(static_cast<size_t>(count), 0.0);
    stats->iterations.assign(static_cast<size_t>(count), 0);
  }
  for (int f = 0; f < count; ++f) {
    const int frame = first_frame + f;
    const bool is_key = std::binary_search(key_frames.begin(), key_frames.end(), frame);
    const Pose prior_pose = pose_at(prior, f);
    Pose start = prior_pose;
    Pose previous;
    const bool have_previous = f > 0;
    if (have_previous && !is_key) {
      previous = pose_at(out, f - 1);
      const Pose prior_before = pose_at(prior, f - 1);
      for (size_t s = 0; s < start.rotations.size(); ++s)
        start.rotations[s] = glm::normalize(previous.rotations[s] * glm::inverse(prior_before.rotations[s]) *
                                            prior_pose.rotations[s]);
      start.root_translation = previous.root_translation + prior_pose.root_translation - prior_before.root_translation;
    }
    double rms = 0.0;
    Pose solved = is_key ? prior_pose
                         : solve_frame(ctx, frame, frames[static_cast<size_t>(f)], start, prior_pose,
                                       have_previous ? &previous : nullptr, settings, &rms);
    if (is_key || settings.method == SolveMethod::Interpolation)
      rms = anchor_rms_px(ctx, frame, frames[static_cast<size_t>(f)], solved);
    set_pose(out, f, solved);
    if (stats) stats->rms_px[static_cast<size_t>(f)] = rms;
  }
  return out;
}

// The contours' noise (px per axis) from a solved clip: the median distance between contour points and their
// projected anchors over the non-key frames, over the median of a 2D unit Gaussian's radius (sqrt(2 ln 2)).
double residual_noise_px(const SolveContext& ctx, const std::vector<int>& key_frames, const Motion& motion,
                         int first_frame, const std::vector<FrameContours>& frames) {
  std::vector<double> errors;
  for (int f = 0; f < motion.frame_count; ++f) {
    const int frame = first_frame + f;
    if (std::binary_search(key_frames.begin(), key_frames.end(), frame)) continue;
    const FrameContours projected = project_anchors(ctx, frame, pose_at(motion, f));
    for (size_t c = 0; c < projected.size(); ++c)
      for (size_t i = 0; i < projected[c].size(); ++i)
        errors.push_back(glm::length(projected[c][i] - frames[static_cast<size_t>(f)][c][i]));
  }
  if (errors.empty()) return 0.0;
  auto mid = errors.begin() + static_cast<long>(errors.size() / 2);
  std::nth_element(errors.begin(), mid, errors.end());
  return *mid / std::sqrt(2.0 * std::log(2.0));
}

}  // namespace

Motion solve_motion(const SolveContext& ctx, const std::vector<int>& key_frames, const Motion& key_poses,
                    int first_frame, const std::vector<FrameContours>& frames, const SolveSettings& settings,
                    SolveStats* stats) {
  const RigModel& model = ctx.model();
  if (key_poses.segment_count != model.segment_count())
    throw InvalidArgument("solve: key poses have " + std::to_string(key_poses.segment_count) +
                          " segments, the rig " + std::to_string(model.segment_count()));
  const LeastSquaresSettings& ls = settings.least_squares;
  if (settings.method == SolveMethod::LeastSquares && ls.adapt_prior_to_noise &&
      (!(ls.prior_deviation_rad > 0.0) || !std::isfinite(ls.prior_deviation_rad) || !(ls.min_adapted_weight >= 0.0) ||
       !std::isfinite(ls.min_adapted_weight)))
    throw InvalidArgument("least squares: prior_deviation_rad must be > 0 and min_adapted_weight >= 0");
  const int count = static_cast<int>(frames.size());
  for (int f = 0; f < count; ++f) ctx.check_frame(frames[static_cast<size_t>(f)], first_frame + f);
  Motion prior = interpolate_key_frames(key_frames, key_poses, first_frame, count, settings.interpolation);
  enforce_limits(model, prior);
  Motion out = solve_pass(ctx, key_frames, prior, first_frame, frames, settings, stats);
  if (settings.method == SolveMethod::LeastSquares && ls.adapt_prior_to_noise) {
    const double noise = residual_noise_px(ctx, key_frames, out, first_frame, frames);
    // Fixed anchors made by anchoring carry a depth error the residuals cannot show (it lies along the rays):
    // their solves keep at least the given prior weight. Outline anchors model the contours exactly.
    bool all_outline = true;
    for (const ContourSetup& c : ctx.contours())
      for (const ContourAnchors& set : c.anchors)
        for (const Anchor& a : set.points) all_outline = all_outline && a.kind == AnchorKind::Outline;
    const double floor = all_outline ? ls.min_adapted_weight : std::max(ls.min_adapted_weight, ls.prior_weight);
    const double weight = std::max(noise / ls.prior_deviation_rad, floor);
    SolveSettings adapted = settings;
    LeastSquaresSettings& a = adapted.least_squares;
    a.translation_prior_weight = ls.prior_weight > 0.0 ? ls.translation_prior_weight * weight / ls.prior_weight : weight;
    a.depth_prior_weight = ls.prior_weight > 0.0 ? ls.depth_prior_weight * weight / ls.prior_weight : weight;
    a.prior_weight = a.smoothness_weight = weight;
    out = solve_pass(ctx, key_frames, prior, first_frame, frames, adapted, stats);
  }
  if (settings.foot_contact.enabled) clean_up_foot_contacts(model, out, settings.foot_contact);
  if (settings.filter) filter_motion(out, settings.filter_settings);
  enforce_limits(model, out);
  return out;
}

int clean_up_foot_contacts(const RigModel& model, Motion& motion, const FootContactSettings& settings) {
  if (motion.segment_count != model.segment_count()) throw InvalidArgument("foot contact: motion does not fit the rig");
  if (settings.min_frames < 1 || !(settings.height_tolerance >= 0.0) || !(settings.speed_tolerance >= 0.0))
    throw InvalidArgument("foot contact: tolerances must be >= 0 and min_frames >= 1");
  int contacts = 0;
  for (int foot : settings.feet) {
    if (foot < 0 || foot >= model.segment_count()) throw InvalidArgument("foot contact: foot segment out of range");
    int chain = -1;
    for (size_t k = 0; k < model.supersegments.size(); ++k)
      if (model.supersegments[k].segments.back() == foot) chain = static_cast<int>(k);
    if (chain < 0)
      throw InvalidArgument("foot contact: no supersegment ends at '" + model.segments[static_cast<size_t>(foot)].name + "'");
    std::vector<glm::dvec3> tail(static_cast<size_t>(motion.frame_count));
    RigData data;
    for (int f = 0; f < motion.frame_count; ++f) {
      forward_kinematics(model, pose_at(motion, f), data);
      tail[static_cast<size_t>(f)] = tail_position(model, data, foot);
    }
    auto planted = [&](int f) {
      const int a = std::max(f - 1, 0), b = std::min(f + 1, motion.frame_count - 1);
      const double speed = b > a ? glm::length(tail[static_cast<size_t>(b)] - tail[static_cast<size_t>(a)]) / (b - a) : 0.0;
      return tail[static_cast<size_t>(f)].z - settings.ground_height <= settings.height_tolerance &&
             speed <= settings.speed_tolerance;
    };
    for (int f = 0; f < motion.frame_count;) {
      if (!planted(f)) { ++f; continue; }
      int end = f;
      while (end < motion.frame_count && planted(end)) ++end;
      if (end - f >= settings.min_frames) {
        glm::dvec3 target(0.0);
        for (int g = f; g < end; ++g) target += tail[static_cast<size_t>(g)];
        target /= double(end - f);
        target.z = settings.ground_height;
        for (int g = f; g < end; ++g) {
          Pose pose = pose_at(motion, g);
          solve_chain_ik(model, chain, target, pose);
          set_pose(motion, g, pose);
        }
        ++contacts;
      }
      f = end;
    }
  }
  return contacts;
}

}  // namespace cmocap::solve
