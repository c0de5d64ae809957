#pragma once
// Brightness and colour balance changes of the footage (clouds, auto exposure, flicker, auto white balance) as
// one gain per colour channel and frame: estimated between consecutive frames, and undone before colours are
// looked up in a model learned in another frame.

#include <algorithm>
#include <cmath>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace cmocap {

// How much brighter a frame is than a reference frame in each channel (B, G, R): one gain for all three is a
// change of brightness, different ones a change of colour balance. Gains must be positive.
struct Gains {
  double b = 1.0, g = 1.0, r = 1.0;
  Gains() = default;
  Gains(double all) : b(all), g(all), r(all) {}  // NOLINT: implicit, a brightness change is a Gains
  Gains(double blue, double green, double red) : b(blue), g(green), r(red) {}
  double operator[](int channel) const { return channel == 0 ? b : channel == 1 ? g : r; }
  double mean() const { return (b + g + r) / 3.0; }
  // How far the channel furthest from 1 is from it.
  double farthest_from_one() const { return std::max({std::abs(b - 1.0), std::abs(g - 1.0), std::abs(r - 1.0)}); }
  Gains operator*(const Gains& o) const { return {b * o.b, g * o.g, r * o.r}; }
  Gains clamped(double lo, double hi) const { return {std::clamp(b, lo, hi), std::clamp(g, lo, hi), std::clamp(r, lo, hi)}; }
  bool operator==(const Gains& o) const { return b == o.b && g == o.g && r == o.r; }
  bool operator!=(const Gains& o) const { return !(*this == o); }
};

// A grey frame (8-bit single-channel, else InvalidArgument) shrunk by area averaging (of every second, third,
// ... row, leaving two per coarse row) to at most kCoarseSide px on its longer side, for estimate_gain:
// small motions shrink to a fraction of a px, and the estimate costs little. Coarse pixels covering any
// near-saturated pixel (>= 250, maybe clipped) are set to 255, which estimate_gain skips.
constexpr int kCoarseSide = 160;
cv::Mat coarse_grey(const cv::Mat& grey);

// How much brighter frame `to` is than frame `from` (coarse_grey images of two frames, 8-bit, same size):
// the median over pixels of their ratio, where the scene moved a little as where it stayed (a moved texture's
// ratios spread evenly about the gain). Pixels near black (quantisation) or near saturation (clipping) in
// either frame are skipped; with fewer than 64 usable pixels the frames are taken as equally bright (1).
// Throws InvalidArgument for images that are not 8-bit single-channel or differ in size.
double estimate_gain(const cv::Mat& from, const cv::Mat& to);

// An 8-bit BGR frame (InvalidArgument otherwise) shrunk as coarse_grey shrinks a grey one, each channel alike;
// coarse pixels covering a near-saturated value are 255 in that channel.
cv::Mat coarse_colour(const cv::Mat& bgr);

// estimate_gain of each channel of two coarse_colour images (8-bit, 3 channels, same size; InvalidArgument
// otherwise).
Gains estimate_gains(const cv::Mat& from, const cv::Mat& to);

// The 8-bit values of a frame `gain` times as bright as a reference frame mapped back to the reference's:
// round(v / gain), clipped to [0, 255] (values clipped at 255 by the camera stay at most 255 / gain: their
// true brightness is lost). 256 entries; gain must be positive (InvalidArgument otherwise).
std::vector<uchar> gain_table(double gain);

// `bgr` (8-bit, 3 channels) with each channel's gain_table applied; `bgr` itself (no copy) when all gains are 1.
cv::Mat undo_gain(const cv::Mat& bgr, const Gains& gain);

}  // namespace cmocap
