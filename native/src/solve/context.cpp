#include "cmocap/solve/context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/quaternion.hpp>
#include <string>

#include "cmocap/core/errors.hpp"

namespace cmocap::solve {

SolveContext::SolveContext(const RigModel& model, const Camera& camera, const std::vector<ContourSetup>& contours)
    : model_(model), camera_(camera), contours_(contours) {
  const int n = model.segment_count();
  if (n == 0) throw InvalidArgument("solve: the rig has no segments");
  subtree_.assign(static_cast<size_t>(n), {});
  chain_.assign(static_cast<size_t>(n), {});
  for (int s = 0; s < n; ++s) {
    const int p = model.segments[static_cast<size_t>(s)].parent;
    if (p >= 0) chain_[static_cast<size_t>(s)] = chain_[static_cast<size_t>(p)];
    chain_[static_cast<size_t>(s)].push_back(s);
    for (int a : chain_[static_cast<size_t>(s)]) subtree_[static_cast<size_t>(a)].push_back(s);
  }
  const std::uint64_t signature = rig_signature(model);
  for (size_t c = 0; c < contours.size(); ++c) {
    const ContourSetup& setup = contours[c];
    const std::string who = "contour " + std::to_string(c) + (setup.name.empty() ? "" : " ('" + setup.name + "')");
    if (setup.anchors.empty()) throw InvalidArgument(who + ": has no anchors");
    const size_t count = setup.anchors.front().points.size();
    if (count == 0) throw InvalidArgument(who + ": has no points");
    for (const ContourAnchors& set : setup.anchors) {
      if (set.rig != signature)
        throw InvalidArgument(who + ": anchors were made on another rig (frame " + std::to_string(set.frame) + ")");
      if (set.points.size() != count)
        throw InvalidArgument(who + ": anchor frames disagree on the number of points");
      for (const Anchor& a : set.points) {
        if (a.segment < 0 || a.segment >= n) throw InvalidArgument(who + ": anchor segment index out of range");
        if (!std::isfinite(a.local.x) || !std::isfinite(a.local.y) || !std::isfinite(a.local.z))
          throw InvalidArgument(who + ": non-finite anchor position");
        if (a.kind == AnchorKind::Outline) {
          const Segment& seg = model.segments[static_cast<size_t>(a.segment)];
          if (seg.shape.empty())
            throw InvalidArgument(who + ": outline anchor on segment '" + seg.name + "', which has no shape");
          if (a.side != 1 && a.side != -1) throw InvalidArgument(who + ": outline anchor side must be +1 or -1");
          if (!(a.along >= 0.0 && a.along <= seg.length))
            throw InvalidArgument(who + ": outline anchor height outside [0, length] of '" + seg.name + "'");
        }
      }
    }
    if (setup.ik_supersegment >= static_cast<int>(model.supersegments.size()))
      throw InvalidArgument(who + ": IK supersegment index out of range");
    if (setup.distal_from >= n) throw InvalidArgument(who + ": distal_from segment index out of range");
    if (!(setup.weight >= 0.0) || !std::isfinite(setup.weight)) throw InvalidArgument(who + ": weight must be >= 0");
    point_counts_.push_back(static_cast<int>(count));
  }
}

const ContourAnchors& SolveContext::anchors_for(int contour, int frame) const {
  const auto& sets = contours_[static_cast<size_t>(contour)].anchors;
  size_t best = 0;
  for (size_t i = 1; i < sets.size(); ++i)
    if (std::abs(sets[i].frame - frame) < std::abs(sets[best].frame - frame)) best = i;
  return sets[best];
}

void SolveContext::check_frame(const FrameContours& points, int frame) const {
  const std::string where = "frame " + std::to_string(frame);
  if (points.size() != contours_.size())
    throw InvalidArgument(where + ": " + std::to_string(points.size()) + " contours given, " +
                          std::to_string(contours_.size()) + " set up");
  for (size_t c = 0; c < points.size(); ++c) {
    if (static_cast<int>(points[c].size()) != point_counts_[c])
      throw InvalidArgument(where + ", contour " + std::to_string(c) + ": " + std::to_string(points[c].size()) +
                            " points, its anchors have " + std::to_string(point_counts_[c]));
    for (const auto& p : points[c])
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw InvalidArgument(where + ", contour " + std::to_string(c) + ": non-finite point");
  }
}

std::vector<int> SolveContext::pulled_segments(int contour, int a) const {
  const ContourSetup& setup = contours_[static_cast<size_t>(contour)];
  const std::vector<int>& path = chain_[static_cast<size_t>(a)];
  if (setup.scope == PullScope::Distal) {
    const int from = setup.distal_from < 0 ? 0 : setup.distal_from;
    const auto it = std::find(path.begin(), path.end(), from);
    if (it == path.end()) return {a};
    return std::vector<int>(it, path.end());
  }
  if (setup.scope == PullScope::Supersegment) {
    for (const Supersegment& ss : model_.supersegments) {
      const auto it = std::find(ss.segments.begin(), ss.segments.end(), a);
      if (it != ss.segments.end()) return std::vector<int>(ss.segments.begin(), it + 1);
    }
  }
  return {a};
}

void update_subtree(const SolveContext& ctx, const Pose& pose, RigData& data, int s) {
  for (int d : ctx.subtree(s)) data.world[static_cast<size_t>(d)] = segment_world(ctx.model(), pose, data, d);
}

}  // namespace cmocap::solve
