#pragma once
// Colour statistics of an object and its surroundings near each part of a closed contour (windows along
// it, as in Video SnapCut's local classifiers): a hoof may look like the sand somewhere along the contour
// but not next to itself, where the sand's and the hoof's colours are both known. Each window's counts are
// smoothed towards the contour-wide ColourModel (a Dirichlet prior), so sparse windows fall back to it.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/contours/contour.hpp"
#include "cmocap/tracking/colour_model.hpp"

namespace cmocap {

struct LocalColours {
  int stride = 1;  // window w is centred on point w * stride; point i uses window round(i / stride)
  int points = 0;  // the contour's point count
  double radius = 0.0;  // the windows' radius, px
  // Per window: colour counts (16^3 BGR cells, as ColourModel's) of the inside and of the surroundings band
  // within the window's disc, and their totals.
  std::vector<std::vector<float>> inside, outside;
  std::vector<float> inside_total, outside_total;
  bool empty() const { return inside.empty(); }
  int window_of(int point) const;
};

// Learns the windows' counts in the 8-bit BGR frame `bgr` around the closed contour `points`: discs of
// `radius` px on every stride-th point (at most `max_windows` windows), inside eroded by `inset` px, the
// surroundings in the band `band_near`..`band_far` px outside (as learn_colour_model). Large boxes are
// counted on every second (third, ...) pixel; the counts are then per counted pixel.
LocalColours learn_local_colours(const cv::Mat& bgr, const Points& points, double inset, double band_near,
                                 double band_far, double radius, int max_windows = 64);

// `key`'s surroundings counts blended with `fresh`'s (same contour size), each normalised to its own total
// first: (1 - weight) * key + weight * fresh, totals alike. The inside counts stay `key`'s. weight in [0, 1].
LocalColours blend_local_outside(const LocalColours& key, const LocalColours& fresh, double weight);

// As sample_outside_log_ratio for the contour-wide `global` model, but row i of the sample maps (point i's
// samples) uses point i's window: P(colour | window) = (count + prior * P_global) / (total + prior), for the
// inside and the surroundings. `local` must have map_x.rows points; `global` must not be empty.
cv::Mat sample_local_log_ratio(const LocalColours& local, const ColourModel& global, double prior, const cv::Mat& bgr,
                               const cv::Mat& map_x, const cv::Mat& map_y, float clip);

}  // namespace cmocap
