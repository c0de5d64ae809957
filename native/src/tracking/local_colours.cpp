#include "cmocap/tracking/local_colours.hpp"

#include <algorithm>
#include <cmath>
#include <glm/vec2.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr int kBins = 16, kShift = 4, kCells = kBins * kBins * kBins;  // ColourModel's cells
constexpr float kFloor = 1e-4f;              // as ColourModel's: an unseen colour is not infinitely unlikely
constexpr double kMaxModelPixels = 40000.0;  // pixels of a box counted at full resolution

inline int cell(const cv::Vec3b& c) { return ((c[0] >> kShift) * kBins + (c[1] >> kShift)) * kBins + (c[2] >> kShift); }

}  // namespace

int LocalColours::window_of(int point) const {
  const int windows = static_cast<int>(inside.size());
  return static_cast<int>(std::lround(static_cast<double>(point) / stride)) % windows;
}

LocalColours learn_local_colours(const cv::Mat& bgr, const Points& points, double inset, double band_near,
                                 double band_far, double radius, int max_windows) {
  LocalColours out;
  const int n = static_cast<int>(points.size());
  const cv::Rect box = contour_box(points, band_far + 2.0, bgr.size());
  if (n < 3 || box.width < 4 || box.height < 4 || max_windows < 1) return out;
  const int step = std::max(1, static_cast<int>(std::floor(std::sqrt(box.area() / kMaxModelPixels))));
  Points local(points.size());
  for (size_t i = 0; i < points.size(); ++i) local[i] = (points[i] - glm::dvec2(box.x, box.y)) / static_cast<double>(step);
  cv::Mat image;
  if (step > 1)
    cv::resize(bgr(box), image, cv::Size(box.width / step, box.height / step), 0, 0, cv::INTER_NEAREST);
  else
    image = bgr(box);
  const cv::Rect roi(0, 0, image.cols, image.rows);
  const cv::Mat inside = contour_region_mask(local, true, 0.0, roi);
  cv::Mat core, near, far;
  if (inset > 0.0) cv::erode(inside, core, disc_element(inset / step)); else core = inside;
  cv::dilate(inside, near, disc_element(band_near / step));
  cv::dilate(inside, far, disc_element(band_far / step));
  const cv::Mat band = far & ~near;

  out.points = n;
  out.radius = radius;
  out.stride = (n + max_windows - 1) / max_windows;
  const int windows = (n + out.stride - 1) / out.stride;
  out.inside.assign(static_cast<size_t>(windows), std::vector<float>(kCells, 0.0f));
  out.outside = out.inside;
  out.inside_total.assign(static_cast<size_t>(windows), 0.0f);
  out.outside_total = out.inside_total;
  const double r = std::max(1.0, radius / step);
  const int ri = static_cast<int>(std::ceil(r));
  for (int w = 0; w < windows; ++w) {
    const glm::dvec2 c = local[static_cast<size_t>(w * out.stride)];
    const int cx = static_cast<int>(std::lround(c.x)), cy = static_cast<int>(std::lround(c.y));
    std::vector<float>& in = out.inside[static_cast<size_t>(w)];
    std::vector<float>& bg = out.outside[static_cast<size_t>(w)];
    for (int y = std::max(0, cy - ri); y <= std::min(image.rows - 1, cy + ri); ++y) {
      const cv::Vec3b* row = image.ptr<cv::Vec3b>(y);
      const uchar* is_core = core.ptr<uchar>(y);
      const uchar* is_band = band.ptr<uchar>(y);
      for (int x = std::max(0, cx - ri); x <= std::min(image.cols - 1, cx + ri); ++x) {
        if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) > r * r) continue;
        if (is_core[x]) in[static_cast<size_t>(cell(row[x]))] += 1.0f, out.inside_total[static_cast<size_t>(w)] += 1.0f;
        if (is_band[x]) bg[static_cast<size_t>(cell(row[x]))] += 1.0f, out.outside_total[static_cast<size_t>(w)] += 1.0f;
      }
    }
  }
  return out;
}

LocalColours blend_local_outside(const LocalColours& key, const LocalColours& fresh, double weight) {
  if (key.empty() || fresh.empty() || fresh.inside.size() != key.inside.size()) return key;
  const float u = static_cast<float>(std::clamp(weight, 0.0, 1.0));
  LocalColours out = key;
  for (size_t w = 0; w < key.outside.size(); ++w) {
    const float tk = key.outside_total[w], tf = fresh.outside_total[w];
    if (tf <= 0.0f) continue;
    const float total = tk > 0.0f ? (1.0f - u) * tk + u * tf : tf;
    const float a = tk > 0.0f ? (1.0f - u) * total / tk : 0.0f, b = (tk > 0.0f ? u : 1.0f) * total / tf;
    for (size_t c = 0; c < out.outside[w].size(); ++c) out.outside[w][c] = a * key.outside[w][c] + b * fresh.outside[w][c];
    out.outside_total[w] = total;
  }
  return out;
}

cv::Mat sample_local_log_ratio(const LocalColours& local, const ColourModel& global, double prior, const cv::Mat& bgr,
                               const cv::Mat& map_x, const cv::Mat& map_y, float clip) {
  cv::Mat out(map_x.size(), CV_32F, cv::Scalar(0.0f));
  if (local.empty() || global.empty() || bgr.empty()) return out;
  const float* gin = global.inside.ptr<float>();
  const float* gout = global.outside.ptr<float>();
  const float a = static_cast<float>(std::max(0.0, prior));
  const int w = bgr.cols, h = bgr.rows;
  for (int r = 0; r < out.rows; ++r) {
    const size_t win = static_cast<size_t>(local.window_of(r));
    const std::vector<float>& in = local.inside[win];
    const std::vector<float>& bg = local.outside[win];
    const float in_norm = 1.0f / (local.inside_total[win] + a), bg_norm = 1.0f / (local.outside_total[win] + a);
    auto ratio = [&](int x, int y) {
      const size_t c = static_cast<size_t>(cell(bgr.at<cv::Vec3b>(std::clamp(y, 0, h - 1), std::clamp(x, 0, w - 1))));
      const float p_in = (in[c] + a * gin[c]) * in_norm, p_out = (bg[c] + a * gout[c]) * bg_norm;
      return std::clamp(std::log((p_out + kFloor) / (p_in + kFloor)), -clip, clip);
    };
    for (int k = 0; k < out.cols; ++k) {
      const float x = std::clamp(map_x.at<float>(r, k), 0.0f, static_cast<float>(w - 1));
      const float y = std::clamp(map_y.at<float>(r, k), 0.0f, static_cast<float>(h - 1));
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
      out.at<float>(r, k) = (1 - fy) * ((1 - fx) * ratio(x0, y0) + fx * ratio(x0 + 1, y0)) +
                            fy * ((1 - fx) * ratio(x0, y0 + 1) + fx * ratio(x0 + 1, y0 + 1));
    }
  }
  return out;
}

}  // namespace cmocap
