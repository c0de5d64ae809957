#pragma once
// Anchoring (paper section 5.1): in an anchor frame, where the model is aligned with the image, each contour
// vertex is tied to the nearest segment axis and stored in that segment's local frame.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "cmocap/rig/kinematics.hpp"
#include "cmocap/rig/model.hpp"
#include "cmocap/rig/pose.hpp"
#include "cmocap/solve/camera.hpp"

namespace cmocap::solve {

// Fixed: a material point of the segment (the paper's anchor). Outline: a point on the segment's outline
// (outline.hpp) at a fixed height and side, which slides over the body surface as the segment turns.
enum class AnchorKind { Fixed, Outline };

// One contour vertex tied to a segment.
struct Anchor {
  int segment = -1;
  glm::dvec3 local{0.0};  // Fixed: the point in the segment's local frame. Outline: where it was when anchored.
  AnchorKind kind = AnchorKind::Fixed;
  double along = 0.0;     // Outline: height along the segment's +Y, in [0, length] (rig units).
  int side = 1;           // Outline: +1 or -1, which edge of the segment's image.
};

// A fingerprint of a rig's hierarchy (segment names and parents), so anchors made on one rig are refused
// on another.
std::uint64_t rig_signature(const RigModel& model);

// The anchors of one contour made in one anchor frame.
struct ContourAnchors {
  int frame = 0;
  std::uint64_t rig = 0;       // rig_signature of the rig they were made on.
  std::vector<Anchor> points;  // One per contour vertex, in contour order.
};

// Which segments a contour may anchor to: all, the segments of one supersegment, or one segment.
// Builds the candidate list (segment indices); names are checked (InvalidArgument naming the unknown one).
std::vector<int> anchor_candidates_all(const RigModel& model);
std::vector<int> anchor_candidates_supersegment(const RigModel& model, const std::string& supersegment);
std::vector<int> anchor_candidates_segment(const RigModel& model, const std::string& segment);

// Where along its viewing ray a vertex is anchored.
enum class AnchorDepth {
  Axis,     // The paper's rule: the depth of the point on the segment axis nearest the ray.
  Surface,  // Beyond the paper: where the ray first meets the segment's body surface (its shape sections), or
            // where it passes closest to it (a silhouette vertex); segments without shape use Axis.
  Outline,  // Beyond the paper: an outline anchor (AnchorKind::Outline) at the outline point nearest the vertex
            // in the image, for contours that follow the body's edge; segments without shape use Axis.
};

// Anchors the contour `points` (pixels) in `frame` where the rig has `pose`. Each vertex goes to the
// candidate whose projected head-tail axis is nearest in 2D. Axis and Surface place it on its own viewing ray
// at the chosen depth, so the anchor projects exactly onto the vertex; Outline ties it to the nearest point of
// that segment's outline (the vertex's offset from the outline, noise in a tracked contour, is dropped).
ContourAnchors anchor_contour(const RigModel& model, const Pose& pose, const Camera& camera, int frame,
                              const std::vector<glm::dvec2>& points, const std::vector<int>& candidates,
                              AnchorDepth depth = AnchorDepth::Outline);

}  // namespace cmocap::solve
