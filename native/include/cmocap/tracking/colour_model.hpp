#pragma once
// Colour likelihoods of an object and its surroundings: normalised 3-D colour histograms (BGR) of the inside
// of a closed contour and of a band around it. Cheap to learn and to evaluate per pixel (one lookup), unlike
// GrabCut's mixtures with a graph cut.

#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/brightness.hpp"

namespace cmocap {

struct ColourModel {
  cv::Mat inside;   // 3-D histogram (bins^3, CV_32F) summing to 1; empty when it could not be learned
  cv::Mat outside;  // the same for the band around the contour
  // How many times further from its grey every colour is put before it is binned (>= 1; chroma_stretch).
  double stretch = 1.0;
  bool empty() const { return inside.empty() || outside.empty(); }
};

// Faded colours (haze, dusk, old film, a grey animal) lie within a few grey levels of the grey axis, in the
// same few cells of a 16-level histogram, so object and surroundings look alike. The factor that brings the
// 75th percentile of the pixels' chroma (largest minus smallest channel) in `bgr` up to 30 grey levels, within
// [1, 8]; 1 for footage as coloured as the DAVIS clip (docs/benchmarks.md, "Faded colours").
double chroma_stretch(const cv::Mat& bgr);

// The 8-bit BGR colour at in[0..2] `stretch` times as far from its grey (the channels' mean), rounded and
// clamped to 0..255, into out[0..2]: how every colour is seen before it is binned.
inline void stretch_colour(const uchar* in, uchar* out, float stretch) {
  const float grey = static_cast<float>(in[0] + in[1] + in[2]) * (1.0f / 3.0f);
  for (int c = 0; c < 3; ++c) {
    const float v = grey + stretch * (static_cast<float>(in[c]) - grey);
    out[c] = static_cast<uchar>(v <= 0.0f ? 0 : v >= 255.0f ? 255 : static_cast<int>(v + 0.5f));
  }
}

// `bgr` (8-bit BGR) with every colour stretched so (a copy; `bgr` itself when stretch is 1).
cv::Mat stretched(const cv::Mat& bgr, double stretch);

// Learns both histograms in the 8-bit BGR frame `bgr` from the closed contour `points`: the inside eroded by
// `inset` px (boundary pixels mix both colours), the outside from the band `band_near`..`band_far` px away,
// with the colours stretched by the chroma_stretch of the contour's box (inside and band) when `stretch`.
// Large regions are learned from every second (third, ...) pixel so that the cost stays bounded; returns an
// empty model when either region has too few pixels.
ColourModel learn_colour_model(const cv::Mat& bgr, const Points& points, double inset, double band_near,
                               double band_far, bool stretch = true);

// The outside histogram alone (as learn_colour_model's), for relearning the surroundings each frame; empty
// when the band has too few pixels. `gain`: how much brighter `bgr` is than the frame the model it joins
// was learned in, per channel (its colours are counted as they would be there); `stretch`: that model's.
cv::Mat learn_surroundings(const cv::Mat& bgr, const Points& points, double band_near, double band_far,
                           const Gains& gain = Gains(), double stretch = 1.0);

// The model with its outside histogram blended towards `fresh_outside`: (1 - weight) * model + weight * fresh,
// so that background appearing later (the object moved on) is known. weight in [0, 1].
ColourModel blend_outside(const ColourModel& model, const cv::Mat& fresh_outside, double weight);

// The object's colours near each part of a closed contour (Video SnapCut's local classifiers, Bai et al.,
// SIGGRAPH 2009): per window of consecutive points, the colours of the inside within reach of the window's
// stretch of outline, mixed with the whole inside's. A part whose colours are rare in the whole object (a
// white sock, a dark hoof) is common in its own window. Only the inside is local: the object's parts keep
// their colours as it moves, while the background next to each part changes.
struct LocalColours {
  std::vector<int> first;                      // window w holds points first[w] .. first[w + 1] - 1 (the last: to the end)
  std::vector<std::vector<float>> log_inside;  // per window and colour cell: log of the (floored) probability
  int points = 0;                              // of the contour it was learned for
  bool empty() const { return first.empty(); }
};

// Learns LocalColours of the closed contour `points` in `bgr`: windows of about `window_arc` px of outline
// (at least 5 points each), each taking the inside (eroded by `inset` px) within `reach` px of its stretch,
// mixed with `whole`'s inside histogram (the whole inside) counted as `prior` px, with `whole`'s colour
// stretch. Empty when the contour's box is too small or `whole` is empty.
LocalColours learn_local_colours(const cv::Mat& bgr, const Points& points, const ColourModel& whole,
                                 double window_arc, double reach, double inset, double prior);

// log(p + floor) per cell of a normalised histogram (the halves of the log ratios LogRatioTable holds).
std::vector<float> log_probabilities(const cv::Mat& histogram);

// The model's log ratio per colour cell (outside_log_ratio's values), clipped to +-clip: made once, sampled
// by many searches. Colours are looked up in the model's frame's brightness: those of a frame `gain` times
// as bright are mapped back first (set_gain, brightness.hpp), at no extra cost per lookup.
class LogRatioTable {
 public:
  LogRatioTable() { set_gain(1.0); }  // empty
  LogRatioTable(const ColourModel& model, float clip);
  // From the halves: log_probabilities of the surroundings and of the object (a LocalColours window's),
  // learned with colours stretched by `stretch`.
  LogRatioTable(const std::vector<float>& log_outside, const std::vector<float>& log_inside, float clip,
                double stretch = 1.0);
  bool empty() const { return table_.empty(); }
  // Colours looked up from now on come from a frame `gain` (> 0) times as bright as the model's, per channel.
  void set_gain(const Gains& gain);
  // Inline: it runs once per sampled pixel.
  float at(const cv::Vec3b& bgr) const { return table_[cell(&bgr[0])]; }
  // The cell of the BGR colour at bgr[0..2] (after the gain is undone and the colour stretched).
  size_t cell(const uchar* bgr) const {
    if (stretch_ == 1.0f) return size_t{offset_[0][bgr[0]]} + offset_[1][bgr[1]] + offset_[2][bgr[2]];
    const uchar undone[3] = {undone_[0][bgr[0]], undone_[1][bgr[1]], undone_[2][bgr[2]]};
    uchar s[3];
    stretch_colour(undone, s, stretch_);
    return (size_t{s[0]} >> kShift) * kBins * kBins + (size_t{s[1]} >> kShift) * kBins + (s[2] >> kShift);
  }
  // Per cell, 255 where the log ratio is below `threshold` and 0 elsewhere (a byte lookup for pixel loops).
  std::vector<uchar> below(float threshold) const;
  static constexpr int kBins = 16, kShift = 4;  // bins per channel; 256 / kBins = 2^kShift
  static_assert((256 >> kShift) == kBins, "bins must match the shift");

 private:
  std::vector<float> table_;
  // Per channel and 8-bit value: that channel's part of the cell index (the bin times its stride).
  std::array<std::array<uint16_t, 256>, 3> offset_;
  std::array<std::array<uchar, 256>, 3> undone_;  // per channel, each 8-bit value with its gain undone (stretched colours)
  float stretch_ = 1.0f;
};

// The table's log ratio interpolated bilinearly at the positions (map_x, map_y) (CV_32F, any shape, pixel
// coordinates of `bgr`, clamped to the image): the same as sampling outside_log_ratio's whole map (clipped),
// at the cost of the samples only. Zero everywhere for an empty model.
cv::Mat sample_outside_log_ratio(const LogRatioTable& table, const cv::Mat& bgr, const cv::Mat& map_x, const cv::Mat& map_y);

// log(P(colour | outside) / P(colour | inside)) for each pixel of the BGR image `bgr` (CV_32F, same size):
// positive where a pixel looks like the surroundings, negative where it looks like the object.
cv::Mat outside_log_ratio(const ColourModel& model, const cv::Mat& bgr);

}  // namespace cmocap
