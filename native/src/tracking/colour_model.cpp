#include "cmocap/tracking/colour_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/vec2.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

constexpr int kBins = LogRatioTable::kBins;  // per channel: 4096 cells, enough samples per cell for a contour
constexpr float kFloor = 1e-4f;           // probability floor: an unseen colour is not infinitely unlikely
constexpr int kMinPixels = 32;
constexpr double kMaxModelPixels = 10000.0;  // pixels of a box learned at full resolution
// chroma_stretch: the chroma (grey levels) the 75th percentile is brought up to, and the largest factor (JPEG's
// halved chroma resolution and noise grow with it).
constexpr double kChromaTarget = 30.0, kMaxStretch = 8.0;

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

// The contour's box at the learning resolution: subsampled by an integer step (no colour mixing) when the box
// is large, since histograms need no more pixels; `inside` is the contour's filled region there.
struct LearningView {
  cv::Mat image, inside;
  std::vector<cv::Point> polyline;  // the contour in the view's pixels
  int step = 1;
  bool empty() const { return image.empty(); }
};

LearningView learning_view(const cv::Mat& bgr, const Points& points, double band_far, const Gains& gain = Gains()) {
  LearningView view;
  const cv::Rect box = contour_box(points, band_far + 2.0, bgr.size());
  if (box.width < 4 || box.height < 4) return view;
  view.step = std::max(1, static_cast<int>(std::floor(std::sqrt(box.area() / kMaxModelPixels))));
  Points local(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    local[i] = (points[i] - glm::dvec2(box.x, box.y)) / static_cast<double>(view.step);
  if (view.step > 1)
    cv::resize(bgr(box), view.image, cv::Size(box.width / view.step, box.height / view.step), 0, 0, cv::INTER_NEAREST);
  else
    view.image = bgr(box);
  view.image = undo_gain(view.image, gain);  // the view's pixels only
  view.inside = contour_region_mask(local, true, 0.0, cv::Rect(0, 0, view.image.cols, view.image.rows));
  view.polyline = integer_polyline(local, {0, 0});
  return view;
}

// Pixels `near`..`far` px outside the region (px of the full frame): the contour drawn with round-capped
// lines as wide as the band's edges, which costs the band's area only (a dilation's grows with its radius).
cv::Mat band_outside(const LearningView& view, double near, double far) {
  const double step = static_cast<double>(view.step);
  const auto width = [step](double r) { return std::max(1, static_cast<int>(std::lround(2.0 * r / step))); };
  cv::Mat band = cv::Mat::zeros(view.inside.size(), CV_8U);
  const std::vector<std::vector<cv::Point>> poly{view.polyline};
  cv::polylines(band, poly, true, 255, width(far));
  cv::polylines(band, poly, true, 0, width(near));
  band.setTo(0, view.inside);
  return band;
}

}  // namespace

double chroma_stretch(const cv::Mat& bgr) {
  int counts[256] = {0};
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* p = bgr.ptr<uchar>(y);
    for (int x = 0; x < bgr.cols; ++x, p += 3) ++counts[std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]})];
  }
  const long total = static_cast<long>(bgr.total());
  if (total == 0) return 1.0;
  long seen = 0;
  int chroma = 0;
  while (chroma < 255 && (seen += counts[chroma]) < (3 * total + 3) / 4) ++chroma;
  return chroma >= kChromaTarget ? 1.0 : std::min(kMaxStretch, kChromaTarget / std::max(chroma, 1));
}

cv::Mat stretched(const cv::Mat& bgr, double stretch) {
  if (stretch == 1.0) return bgr;
  cv::Mat out(bgr.size(), CV_8UC3);
  const float k = static_cast<float>(stretch);
  for (int y = 0; y < bgr.rows; ++y) {
    const uchar* in = bgr.ptr<uchar>(y);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < bgr.cols; ++x) stretch_colour(in + 3 * x, o + 3 * x, k);
  }
  return out;
}

ColourModel learn_colour_model(const cv::Mat& bgr, const Points& points, double inset, double band_near,
                               double band_far, bool stretch) {
  ColourModel model;
  LearningView view = learning_view(bgr, points, band_far);
  if (view.empty()) return model;
  if (stretch) model.stretch = chroma_stretch(view.image);
  view.image = stretched(view.image, model.stretch);
  cv::Mat core;
  if (inset > 0.0) cv::erode(view.inside, core, disc_element(inset / view.step)); else core = view.inside;
  model.inside = normalised_histogram(view.image, core);
  model.outside = normalised_histogram(view.image, band_outside(view, band_near, band_far));
  if (model.empty()) model = ColourModel{};
  return model;
}

LocalColours learn_local_colours(const cv::Mat& bgr, const Points& points, const ColourModel& whole,
                                 double window_arc, double reach, double inset, double prior) {
  LocalColours local;
  const int n = static_cast<int>(points.size());
  LearningView view = learning_view(bgr, points, 0.0);  // the inside only: no band around it
  const cv::Mat& whole_inside = whole.inside;
  if (view.empty() || whole_inside.empty() || n < 3) return local;
  view.image = stretched(view.image, whole.stretch);
  cv::Mat core;
  if (inset > 0.0) cv::erode(view.inside, core, disc_element(inset / view.step)); else core = view.inside;
  const int windows = std::clamp(static_cast<int>(std::lround(arc_length(points, true) / window_arc)), 1, std::max(1, n / 5));
  const double prior_counts = prior / (static_cast<double>(view.step) * view.step);  // in learning pixels
  const int width = std::max(1, static_cast<int>(std::lround(2.0 * reach / view.step)));
  const int channels[] = {0, 1, 2};
  const int sizes[] = {kBins, kBins, kBins};
  const float range[] = {0.0f, 256.0f};
  const float* ranges[] = {range, range, range};
  local.points = n;
  cv::Mat near(core.size(), CV_8U);
  for (int w = 0; w < windows; ++w) {
    const int a = w * n / windows, b = (w + 1) * n / windows;
    // The inside within reach of the window's stretch of outline (to the next window's first point).
    std::vector<cv::Point> stretch(view.polyline.begin() + a, view.polyline.begin() + b);
    stretch.push_back(view.polyline[static_cast<size_t>(b % n)]);
    near.setTo(0);
    cv::polylines(near, std::vector<std::vector<cv::Point>>{stretch}, false, 255, width);
    near &= core;
    cv::Mat counts;
    cv::calcHist(&view.image, 1, channels, near, counts, 3, sizes, ranges);
    cv::Mat mixed;
    cv::addWeighted(counts, 1.0, whole_inside, prior_counts, 0.0, mixed);
    mixed /= cv::sum(counts)[0] + prior_counts;
    local.first.push_back(a);
    local.log_inside.push_back(log_probabilities(mixed));
  }
  return local;
}

std::vector<float> log_probabilities(const cv::Mat& histogram) {
  std::vector<float> out(histogram.total());
  const float* h = histogram.ptr<float>();
  for (size_t k = 0; k < out.size(); ++k) out[k] = std::log(h[k] + kFloor);
  return out;
}

cv::Mat learn_surroundings(const cv::Mat& bgr, const Points& points, double band_near, double band_far,
                           const Gains& gain, double stretch) {
  LearningView view = learning_view(bgr, points, band_far, gain);
  if (view.empty()) return cv::Mat();
  view.image = stretched(view.image, stretch);
  return normalised_histogram(view.image, band_outside(view, band_near, band_far));
}

ColourModel blend_outside(const ColourModel& model, const cv::Mat& fresh_outside, double weight) {
  if (fresh_outside.empty() || model.empty()) return model;
  const double w = std::clamp(weight, 0.0, 1.0);
  ColourModel out{model.inside, cv::Mat(), model.stretch};
  cv::addWeighted(model.outside, 1.0 - w, fresh_outside, w, 0.0, out.outside);
  return out;
}

namespace {

// The log ratio of every histogram cell.
std::vector<float> ratio_table(const ColourModel& model) {
  std::vector<float> table(static_cast<size_t>(kBins * kBins * kBins));
  const float* in = model.inside.ptr<float>();
  const float* bg = model.outside.ptr<float>();
  for (size_t k = 0; k < table.size(); ++k) {
    const float r = std::log((bg[k] + kFloor) / (in[k] + kFloor));
    // Equal shares normalised from different pixel counts differ by float rounding: that is no evidence.
    table[k] = std::abs(r) < 1e-5f ? 0.0f : r;
  }
  return table;
}

}  // namespace

LogRatioTable::LogRatioTable(const ColourModel& model, float clip) : stretch_(static_cast<float>(model.stretch)) {
  set_gain(1.0);
  if (model.empty()) return;
  table_ = ratio_table(model);
  for (auto& v : table_) v = std::clamp(v, -clip, clip);
}

LogRatioTable::LogRatioTable(const std::vector<float>& log_outside, const std::vector<float>& log_inside, float clip,
                             double stretch)
    : stretch_(static_cast<float>(stretch)) {
  set_gain(1.0);
  if (log_outside.size() != log_inside.size() || log_outside.size() != static_cast<size_t>(kBins * kBins * kBins)) return;
  table_.resize(log_outside.size());
  for (size_t k = 0; k < table_.size(); ++k) table_[k] = std::clamp(log_outside[k] - log_inside[k], -clip, clip);
}

void LogRatioTable::set_gain(const Gains& gain) {
  const int stride[3] = {kBins * kBins, kBins, 1};  // B, G, R
  for (int c = 0; c < 3; ++c) {
    const std::vector<uchar> undone = gain_table(gain[c]);
    std::copy(undone.begin(), undone.end(), undone_[c].begin());
    for (size_t v = 0; v < 256; ++v) offset_[c][v] = static_cast<uint16_t>((undone[v] >> kShift) * stride[c]);
  }
}

std::vector<uchar> LogRatioTable::below(float threshold) const {
  std::vector<uchar> out(table_.size());
  for (size_t k = 0; k < table_.size(); ++k) out[k] = table_[k] < threshold ? 255 : 0;
  return out;
}

cv::Mat sample_outside_log_ratio(const LogRatioTable& table, const cv::Mat& bgr, const cv::Mat& map_x,
                                 const cv::Mat& map_y) {
  cv::Mat out(map_x.size(), CV_32F, cv::Scalar(0.0f));
  if (table.empty() || bgr.empty()) return out;
  const int w = bgr.cols, h = bgr.rows;
  auto at = [&](int x, int y) { return table.at(bgr.at<cv::Vec3b>(std::clamp(y, 0, h - 1), std::clamp(x, 0, w - 1))); };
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
  const LogRatioTable table(model, std::numeric_limits<float>::max());
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x) o[x] = table.at(row[x]);
  }
  return out;
}

}  // namespace cmocap
