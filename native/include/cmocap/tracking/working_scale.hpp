#pragma once
// The resolution the tracker works at. Frames larger than a contour's working size are scaled down to it
// (the longer side), and frames smaller than its minimum working size scaled up to that, so that its pixel
// settings (search ranges, LK window, colour bands) mean the same share of the subject whatever the clip's
// resolution, and the per-pixel work stays bounded. Points are converted between the clip's and the working
// image's pixels, pixel centres kept aligned ((0,0) = the centre of the top-left pixel in both).

#include <glm/vec2.hpp>
#include <opencv2/core/types.hpp>

#include "cmocap/contours/contour.hpp"

namespace cmocap {

struct WorkingScale {
  cv::Size size;                // the working image's size, px
  double sx = 1.0, sy = 1.0;    // working px per clip px, per axis (the rounded size makes them differ)
  bool identity() const { return sx == 1.0 && sy == 1.0; }
  glm::dvec2 to_working(glm::dvec2 p) const { return {(p.x + 0.5) * sx - 0.5, (p.y + 0.5) * sy - 0.5}; }
  glm::dvec2 to_clip(glm::dvec2 p) const { return {(p.x + 0.5) / sx - 0.5, (p.y + 0.5) / sy - 0.5}; }
  Points to_working(const Points& points) const;
  Points to_clip(const Points& points) const;
  bool operator<(const WorkingScale& o) const {
    return size.width != o.size.width ? size.width < o.size.width : size.height < o.size.height;
  }
};

// The scale for frames of `clip` size, a working size (px, the longer side; 0 or at least the clip's: the
// clip's own pixels) and a minimum working size (px: a clip whose longer side is shorter is scaled up to it,
// or to the working size if that is smaller; 0: never scaled up).
WorkingScale working_scale(cv::Size clip, int working_size, int min_working_size = 0);

}  // namespace cmocap
