#include "cmocap/tracking/colour_model.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr int kBins = 16;                 // per channel: 4096 cells, enough samples per cell for a contour
constexpr float kFloor = 1e-4f;           // probability floor: an unseen colour is not infinitely unlikely
constexpr int kMinPixels = 32;

cv::Mat disc(double radius) {
  const int r = std::max(1, static_cast<int>(std::lround(radius)));
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
}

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
  const cv::Mat inside = contour_region_mask(points, true, 0.0, box);
  cv::Mat core, near, far;
  if (inset > 0.0) cv::erode(inside, core, disc(inset)); else core = inside;
  cv::dilate(inside, near, disc(band_near));
  cv::dilate(inside, far, disc(band_far));
  const cv::Mat image = bgr(box);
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

cv::Mat outside_log_ratio(const ColourModel& model, const cv::Mat& bgr) {
  cv::Mat out(bgr.size(), CV_32F, cv::Scalar(0.0f));
  if (model.empty()) return out;
  // One table lookup per pixel: the ratio of every histogram cell first.
  std::vector<float> table(static_cast<size_t>(kBins * kBins * kBins));
  const float* in = model.inside.ptr<float>();
  const float* bg = model.outside.ptr<float>();
  for (size_t k = 0; k < table.size(); ++k) table[k] = std::log((bg[k] + kFloor) / (in[k] + kFloor));
  constexpr int shift = 4;  // 256 / kBins = 2^4
  static_assert((256 >> shift) == kBins, "bins must match the shift");
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x)
      o[x] = table[static_cast<size_t>(((row[x][0] >> shift) * kBins + (row[x][1] >> shift)) * kBins + (row[x][2] >> shift))];
  }
  return out;
}

}  // namespace cmocap
