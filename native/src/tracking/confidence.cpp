#include "cmocap/tracking/confidence.hpp"

#include <algorithm>
#include <cmath>

namespace cmocap {

double edge_support(const TiledMap& edges, const Points& points) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : points) {
    const long x = std::lround(p.x), y = std::lround(p.y);
    if (x >= 0 && y >= 0 && x < edges.size().width && y < edges.size().height)
      sum += edges.at(static_cast<int>(x), static_cast<int>(y), 0);
  }
  return sum / static_cast<double>(points.size());
}

double colour_fit(const cv::Mat& bgr, const Points& points, const LogRatioTable& table, double offset, double clip) {
  if (table.empty() || points.size() < 3 || !(clip > 0.0)) return 0.0;
  // contours::normals point inward for a positive signed area.
  const Points inward = normals(points, true);
  const double towards_inside = signed_area(points) > 0.0 ? offset : -offset;
  const auto ratio_at = [&](glm::dvec2 p, float& value) {
    const long x = std::lround(p.x), y = std::lround(p.y);
    if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) return false;
    value = std::clamp(table.at(bgr.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x))),
                       static_cast<float>(-clip), static_cast<float>(clip));
    return true;
  };
  double sum = 0.0;
  int counted = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    float in = 0.0f, out = 0.0f;
    if (!ratio_at(points[i] + towards_inside * inward[i], in) || !ratio_at(points[i] - towards_inside * inward[i], out)) continue;
    sum += out - in;
    ++counted;
  }
  return counted > 0 ? std::clamp(sum / counted / (2.0 * clip), 0.0, 1.0) : 0.0;
}

double area_consistency(double area, double expected, double tolerance, double scale) {
  if (!(area > 0.0) || !(expected > 0.0) || !(scale > 0.0)) return 0.0;
  return std::exp(-std::max(0.0, std::abs(std::log(area / expected)) - tolerance) / scale);
}

}  // namespace cmocap
