#include "cmocap/tracking/working_scale.hpp"

#include <algorithm>
#include <cmath>

namespace cmocap {

Points WorkingScale::to_working(const Points& points) const {
  if (identity()) return points;
  Points out(points.size());
  std::transform(points.begin(), points.end(), out.begin(), [this](glm::dvec2 p) { return to_working(p); });
  return out;
}

Points WorkingScale::to_clip(const Points& points) const {
  if (identity()) return points;
  Points out(points.size());
  std::transform(points.begin(), points.end(), out.begin(), [this](glm::dvec2 p) { return to_clip(p); });
  return out;
}

WorkingScale working_scale(cv::Size clip, int working_size, int min_working_size) {
  WorkingScale s{clip, 1.0, 1.0};
  const int longer = std::max(clip.width, clip.height);
  // Down to the working size, or up to the minimum (never past the working size).
  int target = longer;
  if (working_size > 0 && longer > working_size)
    target = working_size;
  else if (min_working_size > 0 && longer < min_working_size)
    target = working_size > 0 ? std::min(min_working_size, working_size) : min_working_size;
  if (target == longer || longer <= 0) return s;
  const double factor = static_cast<double>(target) / longer;
  s.size = cv::Size(std::max(1, static_cast<int>(std::lround(clip.width * factor))),
                    std::max(1, static_cast<int>(std::lround(clip.height * factor))));
  s.sx = static_cast<double>(s.size.width) / clip.width;
  s.sy = static_cast<double>(s.size.height) / clip.height;
  return s;
}

}  // namespace cmocap
