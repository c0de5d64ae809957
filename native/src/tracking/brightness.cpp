#include "cmocap/tracking/brightness.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/core/errors.hpp"

namespace cmocap {

namespace {

constexpr uchar kDark = 16;     // below this, quantisation dominates the ratio
constexpr uchar kClipped = 250;  // a full-resolution pixel this bright may be clipped
constexpr uchar kBright = 254;  // coarse pixels above this are marked as holding clipped ones
constexpr size_t kMinPixels = 64;

}  // namespace

namespace {

// coarse_grey / coarse_colour of an 8-bit image of 1 or 3 channels (each channel alike).
cv::Mat coarse(const cv::Mat& image) {
  const double shrink = static_cast<double>(kCoarseSide) / std::max(image.cols, image.rows);
  if (image.empty()) return image.clone();
  if (shrink >= 1.0) {  // small enough already: only the near-saturated pixels marked
    cv::Mat out = image.clone();
    out |= image >= kClipped;
    return out;
  }
  cv::Mat out;
  const cv::Size size(std::max(1, static_cast<int>(std::lround(image.cols * shrink))),
                      std::max(1, static_cast<int>(std::lround(image.rows * shrink))));
  // Every second (third, ...) row when there are plenty, as many as leave two per coarse row (a view, no copy;
  // read only): a fraction of the cost per frame, and a coarse pixel still averages many.
  const int step = std::max(1, image.rows / (2 * size.height));
  const cv::Mat rows(image.rows / step, image.cols, image.type(), const_cast<uchar*>(image.ptr()), step * image.step[0]);
  cv::resize(rows, out, size, 0.0, 0.0, cv::INTER_AREA);
  // A coarse pixel averaging clipped ones is too dark for its true brightness: marked as saturated, channel by
  // channel (a clipped red says nothing about the blue: marking every channel lost the brightening clip's
  // lowest frame, 0.72 -> 0.59).
  cv::Mat clipped;
  cv::resize(rows >= kClipped, clipped, size, 0.0, 0.0, cv::INTER_AREA);
  out |= clipped > 0;
  return out;
}

}  // namespace

cv::Mat coarse_grey(const cv::Mat& grey) {
  if (grey.type() != CV_8UC1) throw InvalidArgument("coarse_grey: the frame must be an 8-bit single-channel image");
  return coarse(grey);
}

cv::Mat coarse_colour(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw InvalidArgument("coarse_colour: the frame must be an 8-bit 3-channel image");
  return coarse(bgr);
}

namespace {

// The median ratio to/from over the pixels whose brightness, as it would be halfway between the frames at
// the gain `guess` (from * sqrt(guess), to / sqrt(guess)), is in both within what neither frame clips or
// loses in quantisation there. Choosing by both alike keeps the ratios of moved texture symmetric about the
// gain (choosing by one frame's value alone favours its darker or brighter pixels); 0 when too few are left.
double median_ratio(const cv::Mat& from, const cv::Mat& to, double guess, int channel, std::vector<float>& ratios) {
  const double root = std::sqrt(guess);
  const double high = kBright / std::max(root, 1.0 / root), low = kDark * std::max(root, 1.0 / root);
  const int channels = from.channels();
  ratios.clear();
  for (int y = 0; y < from.rows; ++y) {
    const uchar* a = from.ptr<uchar>(y) + channel;
    const uchar* b = to.ptr<uchar>(y) + channel;
    for (int x = 0; x < from.cols; ++x, a += channels, b += channels) {
      const double mid_a = *a * root, mid_b = *b / root;
      if (std::min(mid_a, mid_b) >= low && std::max(mid_a, mid_b) <= high)
        ratios.push_back(static_cast<float>(*b) / static_cast<float>(std::max<uchar>(*a, 1)));
    }
  }
  if (ratios.size() < kMinPixels) return 0.0;
  const auto mid = ratios.begin() + static_cast<long>(ratios.size() / 2);
  std::nth_element(ratios.begin(), mid, ratios.end());
  return static_cast<double>(*mid);
}

// estimate_gain of one channel of two images of as many channels.
double channel_gain(const cv::Mat& from, const cv::Mat& to, int channel, std::vector<float>& ratios) {
  // A first guess from all usable pixels, then the pixels chosen by that guess.
  const double first = median_ratio(from, to, 1.0, channel, ratios);
  if (!(first > 0.0)) return 1.0;
  const double second = median_ratio(from, to, first, channel, ratios);
  return second > 0.0 ? second : first;
}

// The buffer of ratios for channel_gain, once both frames are checked: `type`, the same size.
std::vector<float> ratio_buffer(const cv::Mat& from, const cv::Mat& to, int type, const std::string& what) {
  if (from.type() != type || to.type() != type)
    throw InvalidArgument(what + ": the frames must be 8-bit " + (type == CV_8UC1 ? "single-channel" : "3-channel") + " images");
  if (from.size() != to.size()) throw InvalidArgument(what + ": the frames differ in size");
  std::vector<float> ratios;
  ratios.reserve(from.total());
  return ratios;
}

}  // namespace

double estimate_gain(const cv::Mat& from, const cv::Mat& to) {
  std::vector<float> ratios = ratio_buffer(from, to, CV_8UC1, "estimate_gain");
  return channel_gain(from, to, 0, ratios);
}

std::vector<uchar> gain_table(double gain) {
  if (!(gain > 0.0) || !std::isfinite(gain)) throw InvalidArgument("gain_table: the gain must be positive and finite");
  std::vector<uchar> table(256);
  for (int v = 0; v < 256; ++v) table[static_cast<size_t>(v)] = cv::saturate_cast<uchar>(v / gain);
  return table;
}

Gains estimate_gains(const cv::Mat& from, const cv::Mat& to) {
  std::vector<float> ratios = ratio_buffer(from, to, CV_8UC3, "estimate_gains");
  const double b = channel_gain(from, to, 0, ratios), g = channel_gain(from, to, 1, ratios);
  return {b, g, channel_gain(from, to, 2, ratios)};
}

cv::Mat undo_gain(const cv::Mat& bgr, const Gains& gain) {
  if (gain == Gains()) return bgr;
  cv::Mat table(1, 256, CV_8UC3);
  for (int c = 0; c < 3; ++c) {
    const std::vector<uchar> t = gain_table(gain[c]);
    for (int v = 0; v < 256; ++v) table.at<cv::Vec3b>(0, v)[c] = t[static_cast<size_t>(v)];
  }
  cv::Mat out;
  cv::LUT(bgr, table, out);
  return out;
}

}  // namespace cmocap
