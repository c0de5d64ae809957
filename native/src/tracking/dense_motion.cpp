#include "cmocap/tracking/dense_motion.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <vector>

#include "cmocap/tracking/regions.hpp"
#include "cmocap/tracking/colour_model.hpp"

namespace cmocap {

namespace {

constexpr int kMinSamples = 3;

float median(std::vector<float>& v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

Points dense_flow_motion(const cv::Mat& from, const cv::Mat& to, const cv::Mat& from_bgr, const ColourModel& colours,
                         const Points& points, const Points& fallback, const TrackSettings& s) {
  Points out = fallback;
  glm::dvec2 lo = points[0], hi = points[0];
  for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  // The box must hold where the parts go: a quarter of the contour's size around it (and at least 16 px).
  const double margin = std::max(16.0, 0.25 * glm::length(hi - lo));
  const cv::Rect box = contour_box(points, margin, from.size());
  if (box.width < 16 || box.height < 16) return out;
  cv::Mat a = from(box).clone(), b = to(box).clone();  // DIS needs continuous images
  double scale = 1.0;
  if (s.segment_max_pixels > 0.0 && box.area() > s.segment_max_pixels) {
    scale = std::sqrt(s.segment_max_pixels / box.area());
    cv::resize(from(box), a, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::resize(to(box), b, a.size(), 0.0, 0.0, cv::INTER_AREA);
    scale = static_cast<double>(a.cols) / box.width;
  }
  cv::Mat colour = from_bgr(box);
  if (scale != 1.0) cv::resize(from_bgr(box), colour, a.size(), 0.0, 0.0, cv::INTER_NEAREST);
  // Only pixels whose colour is the object's carry its motion (the contour may have taken in background).
  const cv::Mat object_like = outside_log_ratio(colours, colour) < 0.0f;
  cv::Mat flow, back;
  const cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_FAST);
  dis->calc(a, b, flow);
  dis->calc(b, a, back);
  // Forward-backward check per pixel: occluded or ambiguous pixels (background seen through a gap, the
  // object's own edge) do not come back to where they started.
  const double fb_max = s.fb_threshold * scale;

  Points local(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    local[i] = (points[i] - glm::dvec2(box.x, box.y) + 0.5) * scale - 0.5;
  cv::Mat inside = contour_region_mask(local, true, 0.0, cv::Rect(0, 0, a.cols, a.rows));
  cv::erode(inside, inside, disc_element(1.0));  // outline pixels may be background
  if (!colours.empty()) inside &= object_like;
  const double r = std::max(1.5, s.dense_flow_radius * scale);
  const int ri = static_cast<int>(std::ceil(r));
  std::vector<float> dx, dy;
  for (size_t i = 0; i < points.size(); ++i) {
    dx.clear(), dy.clear();
    size_t candidates = 0;
    const int cx = static_cast<int>(std::lround(local[i].x)), cy = static_cast<int>(std::lround(local[i].y));
    for (int y = std::max(0, cy - ri); y <= std::min(a.rows - 1, cy + ri); ++y)
      for (int x = std::max(0, cx - ri); x <= std::min(a.cols - 1, cx + ri); ++x) {
        if (!inside.at<uchar>(y, x) || (x - local[i].x) * (x - local[i].x) + (y - local[i].y) * (y - local[i].y) > r * r)
          continue;
        ++candidates;
        const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
        const long bx = std::lround(static_cast<float>(x) + f[0]), by = std::lround(static_cast<float>(y) + f[1]);
        if (bx < 0 || by < 0 || bx >= a.cols || by >= a.rows) continue;
        const cv::Vec2f g = back.at<cv::Vec2f>(static_cast<int>(by), static_cast<int>(bx));
        if (std::hypot(f[0] + g[0], f[1] + g[1]) > fb_max) continue;
        dx.push_back(f[0]), dy.push_back(f[1]);
      }
    if (dx.size() < static_cast<size_t>(kMinSamples) || 2 * dx.size() < candidates) continue;
    out[i] = points[i] + glm::dvec2(median(dx), median(dy)) / scale;
  }
  return out;
}

}  // namespace cmocap
