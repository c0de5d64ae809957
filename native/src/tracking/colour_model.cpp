#include "cmocap/tracking/colour_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/vec2.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr int kBins = 16;                 // per channel: 4096 cells, enough samples per cell for a contour
constexpr float kFloor = 1e-4f;           // probability floor: an unseen colour is not infinitely unlikely
constexpr int kMinPixels = 32;
constexpr double kMaxModelPixels = 40000.0;  // pixels of a box learned at full resolution


cv::Mat normalised_histogram(const cv::Mat& bgr, const cv::Mat& mask) {
  if (cv::countNonZero(mask) < kMinPixels) return {};
  const int channels[] = {0, 1, 2};
  const int sizes[] = {kBins, kBins, kBins};
  const float range[] = {0.0f, 256.0f};
  const float* ranges[] = {range, range, range};
  cv::Mat hist;
  cv::calcHist(&bgr, 1, channels, mask, hist, 3, sizes, ranges);
  hist /= cv::sum(hist)[0];
  return hist;
}

}  // namespace

ColourModel learn_colour_model(const cv::Mat& bgr, const Points& points, double inset, double band_near,
                               double band_far) {
  ColourModel model;
  const cv::Rect box = contour_box(points, band_far + 2.0, bgr.size());
  if (box.width < 4 || box.height < 4) return model;
  // Subsampled by an integer step (no colour mixing) when the box is large: histograms need no more pixels.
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
  model.inside = normalised_histogram(image, core);
  model.outside = normalised_histogram(image, far & ~near);
  if (model.empty()) model = ColourModel{};
  return model;
}

ColourModel blend_outside(const ColourModel& model, const ColourModel& fresh, double weight) {
  if (fresh.empty() || model.empty()) return model;
  const double w = std::clamp(weight, 0.0, 1.0);
  ColourModel out{model.inside, cv::Mat()};
  cv::addWeighted(model.outside, 1.0 - w, fresh.outside, w, 0.0, out.outside);
  return out;
}

namespace {

// The log ratio of every histogram cell, and the cell of a BGR colour.
std::vector<float> ratio_table(const ColourModel& model) {
  std::vector<float> table(static_cast<size_t>(kBins * kBins * kBins));
  const float* in = model.inside.ptr<float>();
  const float* bg = model.outside.ptr<float>();
  for (size_t k = 0; k < table.size(); ++k) table[k] = std::log((bg[k] + kFloor) / (in[k] + kFloor));
  return table;
}

constexpr int kShift = 4;  // 256 / kBins = 2^4
static_assert((256 >> kShift) == kBins, "bins must match the shift");

inline size_t cell(const cv::Vec3b& c) {
  return static_cast<size_t>(((c[0] >> kShift) * kBins + (c[1] >> kShift)) * kBins + (c[2] >> kShift));
}

}  // namespace

cv::Mat sample_outside_log_ratio(const ColourModel& model, const cv::Mat& bgr, const cv::Mat& map_x,
                                 const cv::Mat& map_y, float clip) {
  cv::Mat out(map_x.size(), CV_32F, cv::Scalar(0.0f));
  if (model.empty() || bgr.empty()) return out;
  std::vector<float> table = ratio_table(model);
  for (auto& v : table) v = std::clamp(v, -clip, clip);
  const int w = bgr.cols, h = bgr.rows;
  auto at = [&](int x, int y) {
    return table[cell(bgr.at<cv::Vec3b>(std::clamp(y, 0, h - 1), std::clamp(x, 0, w - 1)))];
  };
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) {
      const float x = std::clamp(map_x.at<float>(r, c), 0.0f, static_cast<float>(w - 1));
      const float y = std::clamp(map_y.at<float>(r, c), 0.0f, static_cast<float>(h - 1));
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
      out.at<float>(r, c) = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                            fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
    }
  return out;
}

cv::Mat outside_log_ratio(const ColourModel& model, const cv::Mat& bgr) {
  cv::Mat out(bgr.size(), CV_32F, cv::Scalar(0.0f));
  if (model.empty()) return out;
  const std::vector<float> table = ratio_table(model);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x) o[x] = table[cell(row[x])];
  }
  return out;
}

}  // namespace cmocap
