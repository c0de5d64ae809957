#pragma once
// Whether a contour still separates what it separated at its key: the colours just either side of it, point by
// point, against the key's. Tracking that slips onto another edge (a lost leg strung along a fence) changes
// them, while edge strength and corner motion stay high there; the confidence of open contours uses it.

#include <glm/vec3.hpp>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"

namespace cmocap {

struct SideColours {
  // Per point, the mean BGR of the pixels 3, 5 and 7 px along its normal on each side; a side with no
  // sample inside the frame is marked by a negative first component.
  std::vector<glm::dvec3> left, right;
};

SideColours side_colours(const cv::Mat& bgr, const Points& points, bool closed);

// In [0, 1]: the mean over both sides and the points sampled in both of exp(-d^2 / (2 * 50^2)), d the BGR
// distance (grey levels) between a point's colour now and at the key; 0 when sizes differ or nothing compares.
double side_similarity(const SideColours& key, const SideColours& now);

}  // namespace cmocap
