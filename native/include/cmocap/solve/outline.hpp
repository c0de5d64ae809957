#pragma once
// The outline (silhouette) of a segment's body surface, the shape sections of docs/formats.md swept along the
// segment. An outline point sits at a fixed height along the segment, on one side of its outline: the point of
// that cross-section where the viewing ray grazes the surface. It slides over the surface as the body turns,
// as a tracked image edge does, so contours that follow the outline are anchored to it (AnchorKind::Outline).

#include <glm/vec3.hpp>

#include "cmocap/rig/model.hpp"
#include "cmocap/solve/camera.hpp"

namespace cmocap::solve {

// The segment's cross-section at height y (local +Y, rig units), linearly interpolated between sections and
// held beyond the end ones; d_center / d_radius are the derivatives along y. Requires a non-empty shape.
struct SectionAt {
  glm::dvec2 center{0.0}, radius{0.0}, d_center{0.0}, d_radius{0.0};
};
SectionAt section_at(const Segment& segment, double y);

// Where the eye is, in the segment's local frame: the viewing direction for an orthographic camera, the
// camera centre for a perspective one.
struct LocalEye {
  bool perspective = false;
  glm::dvec3 value{0.0};
};

// An outline point with what a solver needs to differentiate it: the surface parameter theta (the point is
// (cx + rx cos theta, y, cz + rz sin theta)), d point / d theta, and d theta / d eye (both local). `grazing`
// is false where the section has no grazing ray (the eye inside its elliptic cylinder, or looking straight
// down the axis): the point is then the section's extreme point across the view and d theta / d eye is zero.
struct OutlinePoint {
  glm::dvec3 local{0.0};
  double theta = 0.0;
  glm::dvec3 d_theta_point{0.0};
  glm::dvec3 d_eye_theta{0.0};
  bool grazing = true;
};

// The outline point of segment at height y on side +1 or -1: the side is the sign of the surface normal's
// component along Y x (viewing direction), i.e. which edge of the segment's image it lies on.
OutlinePoint outline_point(const Segment& segment, double y, int side, const LocalEye& eye);

// The eye of `view` in the frame of a segment whose world transform is `world`.
LocalEye local_eye(const CameraView& view, const glm::dmat4& world);

}  // namespace cmocap::solve
