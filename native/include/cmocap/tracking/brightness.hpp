#pragma once
// Brightness changes of the footage (clouds, auto exposure, flicker) as one gain per frame: estimated
// between consecutive frames, and undone before colours are looked up in a model learned in another frame.

#include <opencv2/core/mat.hpp>
#include <vector>

namespace cmocap {

// A grey frame (8-bit single-channel, else InvalidArgument) shrunk by area averaging (of every second row
// when it has at least 4 per coarse row) to at most kCoarseSide px on its longer side, for estimate_gain:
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

// The 8-bit values of a frame `gain` times as bright as a reference frame mapped back to the reference's:
// round(v / gain), clipped to [0, 255] (values clipped at 255 by the camera stay at most 255 / gain: their
// true brightness is lost). 256 entries; gain must be positive (InvalidArgument otherwise).
std::vector<uchar> gain_table(double gain);

// `bgr` (8-bit) with gain_table(gain) applied to every channel; `bgr` itself (no copy) when gain is 1.
cv::Mat undo_gain(const cv::Mat& bgr, double gain);

}  // namespace cmocap
