#include "cmocap/tracking/side_colours.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace cmocap {

namespace {

constexpr double kOffsets[] = {3.0, 5.0, 7.0};  // px from the contour: past the edge's blur, before the next part
constexpr double kSigma = 50.0;                 // grey levels: lighting drifts less, another surface differs more

glm::dvec3 mean_along(const cv::Mat& bgr, glm::dvec2 p, glm::dvec2 direction) {
  glm::dvec3 sum(0.0);
  int count = 0;
  for (const double o : kOffsets) {
    const long x = std::lround(p.x + o * direction.x), y = std::lround(p.y + o * direction.y);
    if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) continue;
    const cv::Vec3b c = bgr.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x));
    sum += glm::dvec3(c[0], c[1], c[2]);
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : glm::dvec3(-1.0);
}

}  // namespace

SideColours side_colours(const cv::Mat& bgr, const Points& points, bool closed) {
  SideColours out;
  const Points normal = normals(points, closed);
  for (size_t i = 0; i < points.size(); ++i) {
    out.left.push_back(mean_along(bgr, points[i], normal[i]));
    out.right.push_back(mean_along(bgr, points[i], -normal[i]));
  }
  return out;
}

double side_similarity(const SideColours& key, const SideColours& now) {
  if (key.left.size() != now.left.size() || key.right.size() != now.right.size()) return 0.0;
  double sum = 0.0;
  int count = 0;
  for (const auto* sides : {&key.left, &key.right}) {
    const std::vector<glm::dvec3>& then = *sides;
    const std::vector<glm::dvec3>& current = sides == &key.left ? now.left : now.right;
    for (size_t i = 0; i < then.size(); ++i) {
      if (then[i].x < 0.0 || current[i].x < 0.0) continue;
      const glm::dvec3 d = current[i] - then[i];
      sum += std::exp(-glm::dot(d, d) / (2.0 * kSigma * kSigma));
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace cmocap
