#include "cmocap/tracking/boundary_search.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cmocap/tracking/assign.hpp"
#include "cmocap/tracking/chain_labels.hpp"
#include "cmocap/tracking/regions.hpp"

namespace cmocap {

namespace {

// Colour evidence per sample is clipped to +-this (nats): one odd pixel cannot outvote a run of good ones.
constexpr float kLogRatioClip = 3.0f;
// Object colours are learned this far inside the key contour, fresh background colours from this far outside
// the prediction (px): the prediction may be off by a few px, and boundary pixels mix both colours.
constexpr double kInset = 2.0, kKeyNear = 4.0, kFreshNear = 6.0;
// The object's colours near each part (LocalColours): windows of about this much outline, taking the inside
// this far from it, mixed with the whole inside's counted as this many pixels (px; docs/benchmarks.md,
// "Local colours").
constexpr double kLocalWindow = 60.0, kLocalReach = 30.0, kLocalPrior = 4000.0;
// Samples each side of a chosen boundary that judge whether it separates the colours (px).
constexpr int kSupportSamples = 6;
// Boundary samples (4 per point) each point may move along when a loop is rebuilt: 4 points' spacing.
constexpr int kUntangleWindow = 16;

// Outward unit normals of a closed contour (contours::normals points inward for positive signed area).
Points outward_normals(const Points& points) {
  Points n = normals(points, true);
  if (signed_area(points) > 0.0)
    for (auto& v : n) v = -v;
  return n;
}

// Sub-sample position of a minimum at label k from the parabola through its neighbours' costs, in [-0.5, 0.5].
double parabola_offset(const double* cost, int k, int k_count) {
  if (k <= 0 || k + 1 >= k_count) return 0.0;
  const double curvature = cost[k - 1] - 2.0 * cost[k] + cost[k + 1];
  if (!(curvature > 0.0)) return 0.0;
  return std::clamp(0.5 * (cost[k - 1] - cost[k + 1]) / curvature, -0.5, 0.5);
}

// Samples nearer the point than this are not tested against the predicted region: its raster is ambiguous
// within a px or two of the outline (px).
constexpr int kRegionMargin = 3;

// Zeroes the log ratios `q` (n x (2 range + 1), offset k - range along point i's outward normal at (map_x,
// map_y)) beyond where each normal first leaves `region` inwards or first enters it outwards.
void limit_to_region(cv::Mat& q, const cv::Mat& map_x, const cv::Mat& map_y, const cv::Mat& region, int range) {
  const int k_count = q.cols;
  for (int i = 0; i < q.rows; ++i) {
    float* qi = q.ptr<float>(i);
    const float* xs = map_x.ptr<float>(i);
    const float* ys = map_y.ptr<float>(i);
    const auto inside = [&](int k) {
      const long x = std::lround(xs[k]), y = std::lround(ys[k]);
      return x >= 0 && y >= 0 && x < region.cols && y < region.rows && region.at<uchar>(static_cast<int>(y), static_cast<int>(x)) != 0;
    };
    for (int k = range - kRegionMargin; k >= 0; --k)
      if (!inside(k)) {
        std::fill(qi, qi + k + 1, 0.0f);
        break;
      }
    for (int k = range + kRegionMargin; k < k_count; ++k)
      if (inside(k)) {
        std::fill(qi + k, qi + k_count, 0.0f);
        break;
      }
  }
}

}  // namespace

Points untangle_contour(const Points& points, double spacing_weight, double even_spacing) {
  if (points.size() < 3) return points;
  // The contour's own box, not clipped to any image: points off the frame keep their place.
  const auto [lo, hi] = bounding_box(points);
  if (!(hi.x - lo.x < 8192.0 && hi.y - lo.y < 8192.0)) return points;  // bounds the raster (64 MB)
  const cv::Rect box(static_cast<int>(std::floor(lo.x)) - 2, static_cast<int>(std::floor(lo.y)) - 2,
                     static_cast<int>(std::ceil(hi.x - lo.x)) + 5, static_cast<int>(std::ceil(hi.y - lo.y)) + 5);
  cv::Mat region = contour_region_mask(points, true, 0.0, box);
  // Hairline spurs (a point pulled out and back) are not part of the region.
  cv::morphologyEx(region, region, cv::MORPH_OPEN, disc_element(1.0));
  const std::vector<cv::Point> largest = largest_outline(region);
  if (largest.size() < 3) return points;
  Points boundary;
  boundary.reserve(largest.size());
  for (const auto& p : largest) boundary.emplace_back(p.x + box.x, p.y + box.y);
  if (arc_length(boundary, true) <= 0.0) return points;
  // The points are on or near this boundary already (it is made of their own edges): a narrow window will do.
  return assign_in_order(points, boundary, spacing_weight, even_spacing, kUntangleWindow);
}

ColourModel learn_boundary_colours(const cv::Mat& bgr, const Points& points, const TrackSettings& s) {
  return learn_colour_model(bgr, points, kInset, kKeyNear, s.colour_band, s.stretch_colours);
}

LocalColours learn_boundary_local_colours(const cv::Mat& bgr, const Points& points, const ColourModel& model) {
  return learn_local_colours(bgr, points, model, kLocalWindow, kLocalReach, kInset, kLocalPrior);
}

namespace {

// The log-ratio tables of a search: one per window of consecutive points (a single window from point 0
// when the object's colours are the whole inside's).
struct PartTables {
  std::vector<int> first;  // window w holds points first[w] .. first[w + 1] - 1
  std::vector<LogRatioTable> tables;
};

// The colour evidence (clipped log ratios) at the sample positions (one row per point), each point's from its
// window's table.
cv::Mat sample_parts(const PartTables& parts, const cv::Mat& image, const cv::Mat& map_x, const cv::Mat& map_y) {
  cv::Mat q(map_x.size(), CV_32F);
  for (size_t w = 0; w < parts.first.size(); ++w) {
    const int a = parts.first[w], b = w + 1 < parts.first.size() ? parts.first[w + 1] : q.rows;
    if (a < b)
      sample_outside_log_ratio(parts.tables[w], image, map_x.rowRange(a, b), map_y.rowRange(a, b)).copyTo(q.rowRange(a, b));
  }
  return q;
}

// cv::remap (bilinear, replicated border) in bands of rows: OpenCV's takes maps of fewer than SHRT_MAX rows,
// and here a row is a point (a mask's outline of a 4K frame can have more).
cv::Mat remap_rows(const cv::Mat& image, const cv::Mat& map_x, const cv::Mat& map_y) {
  constexpr int kBand = 16384;
  cv::Mat out(map_x.size(), image.type());
  for (int r = 0; r < map_x.rows; r += kBand) {
    const cv::Range rows(r, std::min(map_x.rows, r + kBand));
    cv::Mat band = out.rowRange(rows);
    cv::remap(image, band, map_x.rowRange(rows), map_y.rowRange(rows), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  }
  return out;
}

// `points` when no two of its edges cross, else untangled (loops would turn the normals inside out).
Points untangled(const Points& points, const TrackSettings& s) {
  return is_simple(points) ? points : untangle_contour(points, s.spacing_weight, s.even_spacing);
}

// One search of +-range_px along the normals of `predicted` with the log-ratio tables `colours`.
BoundarySearch search_once(const cv::Mat& bgr, const Points& predicted, const PartTables& colours,
                           const TrackSettings& s, double range_px, const Gains& gain) {
  BoundarySearch out;
  out.points = predicted;
  // Loops (a point carried across its neighbours) would turn the normals inside out: rebuild those first.
  const Points prior = untangled(predicted, s);

  const int range = std::max(1, static_cast<int>(std::lround(range_px)));
  const int k_count = 2 * range + 1;
  const cv::Rect box = contour_box(prior, range + 4.0, bgr.size());
  if (box.width < 4 || box.height < 4) return out;
  // Sample positions: point i, offset k - range px along its outward normal (box coordinates), and 1 px to
  // either side along the tangent for the smoothed colours.
  const int n = static_cast<int>(prior.size());
  const Points normal = outward_normals(prior);
  cv::Mat map_x(n, k_count, CV_32F), map_y(n, k_count, CV_32F);
  cv::Mat side_x[2] = {cv::Mat(n, k_count, CV_32F), cv::Mat(n, k_count, CV_32F)};
  cv::Mat side_y[2] = {cv::Mat(n, k_count, CV_32F), cv::Mat(n, k_count, CV_32F)};
  for (int i = 0; i < n; ++i) {
    const glm::dvec2 nrm = normal[static_cast<size_t>(i)], tangent(-nrm.y, nrm.x);
    for (int k = 0; k < k_count; ++k) {
      const glm::dvec2 p = prior[static_cast<size_t>(i)] + static_cast<double>(k - range) * nrm - glm::dvec2(box.x, box.y);
      map_x.at<float>(i, k) = static_cast<float>(p.x);
      map_y.at<float>(i, k) = static_cast<float>(p.y);
      for (int j = 0; j < 2; ++j) {
        const glm::dvec2 v = p + (j == 0 ? -1.0 : 1.0) * tangent;
        side_x[j].at<float>(i, k) = static_cast<float>(v.x);
        side_y[j].at<float>(i, k) = static_cast<float>(v.y);
      }
    }
  }
  const cv::Mat image = bgr(box);
  cv::Mat q = sample_parts(colours, image, map_x, map_y);
  // Samples off the frame carry no evidence (clamping would make the frame's edge look like the object's).
  cv::Mat off_frame(n, k_count, CV_8U, cv::Scalar(0));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < k_count; ++k) {
      const double x = static_cast<double>(map_x.at<float>(i, k)) + box.x, y = static_cast<double>(map_y.at<float>(i, k)) + box.y;
      if (x < -0.5 || y < -0.5 || x > bgr.cols - 0.5 || y > bgr.rows - 0.5) off_frame.at<uchar>(i, k) = 1, q.at<float>(i, k) = 0.0f;
    }
  // The evidence stops where the normal leaves the predicted region inwards or enters it outwards (a thin
  // part's far side, a neighbouring part): there it says nothing about this point's boundary.
  if (s.search_depth > 0.0) limit_to_region(q, map_x, map_y, contour_region_mask(prior, true, 0.0, box), range);
  // Colours smoothed over about a px (binomial 1-2-1 across and along the normal) before differencing, as a
  // Gaussian blur of the frame would, at the cost of the samples only.
  cv::Mat centre = remap_rows(image, map_x, map_y), sides, colour;
  const cv::Mat left = remap_rows(image, side_x[0], side_y[0]), right = remap_rows(image, side_x[1], side_y[1]);
  centre.convertTo(centre, CV_32FC3, 0.5);
  cv::add(left, right, sides, cv::noArray(), CV_32FC3);
  const cv::Mat across = centre + 0.25 * sides;
  const cv::Mat binomial = (cv::Mat_<float>(1, 3) << 0.25f, 0.5f, 0.25f);
  cv::filter2D(across, colour, -1, binomial, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);

  // Cost of putting the boundary at offset k: samples up to k should look like the object (q < 0), samples
  // beyond it like the surroundings (q > 0); an edge across the normal there lowers it; straying from the
  // prediction raises it.
  cv::Mat unary(n, k_count, CV_64F);
  // For the sub-pixel fit: the prefix sums and the edge and prior terms. Candidates further from the
  // prediction read further beyond it, so the fit compares a label's neighbours over the label's own window.
  cv::Mat sums(n, k_count + 1, CV_64F), rest(n, k_count, CV_64F);
  const int depth = s.search_depth > 0.0 ? std::max(1, static_cast<int>(std::lround(s.search_depth))) : k_count;
  // The region term of a boundary at offset k, from a row of prefix sums `cum` of the evidence: samples up to
  // k against those beyond it, read between the prediction and k and up to search_depth px beyond either
  // (far behind the prediction the evidence is another part's). `window` is the k whose reach is used.
  const auto region_term = [&](const double* cum, int k, int window) {
    const int lo = std::max(0, std::min(window, range) + 1 - depth), hi = std::min(k_count, std::max(window, range) + 1 + depth);
    return 2.0 * cum[k + 1] - cum[lo] - cum[hi];
  };
  for (int i = 0; i < n; ++i) {
    const float* qi = q.ptr<float>(i);
    const cv::Vec3f* ci = colour.ptr<cv::Vec3f>(i);
    double* cum = sums.ptr<double>(i);
    cum[0] = 0.0;
    for (int k = 0; k < k_count; ++k) cum[k + 1] = cum[k] + qi[k];
    for (int k = 0; k < k_count; ++k) {
      const double region = region_term(cum, k, k);
      double edge = 0.0;
      if (k > 0 && k + 1 < k_count && !off_frame.at<uchar>(i, k - 1) && !off_frame.at<uchar>(i, k + 1))
        edge = std::min(1.0, cv::norm(ci[k + 1] - ci[k - 1]) / (2.0 * gain.mean() * s.search_edge_contrast));
      const double t = k - range;
      rest.at<double>(i, k) = -s.search_edge_weight * edge + s.search_prior_weight * t * t;
      unary.at<double>(i, k) = region + rest.at<double>(i, k);
    }
  }
  const std::vector<int> labels = closed_chain_labels(unary, s.search_smoothness);
  // Support: the share of points whose chosen boundary really separates object-like colours inside from
  // surroundings-like colours outside (mean log ratio over kSupportSamples each side differs by > 1 nat).
  int supported = 0;
  for (int i = 0; i < n; ++i) {
    const float* qi = q.ptr<float>(i);
    const int k = labels[static_cast<size_t>(i)];
    double in = 0.0, outside = 0.0;
    int n_in = 0, n_out = 0;
    for (int j = std::max(0, k - kSupportSamples + 1); j <= k; ++j) in += qi[j], ++n_in;
    for (int j = k + 1; j < std::min(k_count, k + 1 + kSupportSamples); ++j) outside += qi[j], ++n_out;
    if (n_in > 0 && n_out > 0 && outside / n_out - in / n_in > 1.0) ++supported;
  }
  Points moved(prior.size());
  for (size_t i = 0; i < prior.size(); ++i) {
    const int k = labels[i];
    double local[3] = {0.0, 0.0, 0.0};
    for (int j = std::max(0, k - 1); j <= std::min(k_count - 1, k + 1); ++j)
      local[j - k + 1] = region_term(sums.ptr<double>(static_cast<int>(i)), j, k) + rest.at<double>(static_cast<int>(i), j);
    const double t = k - range + (k > 0 && k + 1 < k_count ? parabola_offset(local, 1, 3) : 0.0);
    // Like the segmentation's: corrections within its precision are left to the (sub-pixel) prediction.
    const double kept = std::abs(t) > s.segment_tolerance ? t - std::copysign(s.segment_tolerance, t) : 0.0;
    moved[i] = prior[i] + kept * normal[i];
  }
  out.points = untangled(moved, s);
  out.agreement = static_cast<double>(supported) / n;
  out.ok = true;
  return out;
}

}  // namespace

BoundarySearch search_boundary(const cv::Mat& bgr, const Points& predicted, const ColourModel& key_model,
                               const TrackSettings& s, const Gains& gain, const LocalColours* local) {
  if (key_model.empty()) return {predicted, 0.0, false};
  // This frame's surroundings, learned once around the (untangled) prediction: the passes move the contour
  // by a few px only, which changes a 6-25 px band's colours little.
  const Points prior = untangled(predicted, s);
  const ColourModel model =
      blend_outside(key_model, learn_surroundings(bgr, prior, kFreshNear, s.colour_band, gain, key_model.stretch),
                    s.background_update);
  PartTables colours;
  if (local && !local->empty() && local->points == static_cast<int>(prior.size())) {
    const std::vector<float> log_outside = log_probabilities(model.outside);  // once for every window
    colours.first = local->first;
    for (const auto& log_inside : local->log_inside) colours.tables.emplace_back(log_outside, log_inside, kLogRatioClip, model.stretch);
  } else {
    colours.first = {0};
    colours.tables.emplace_back(model, kLogRatioClip);
  }
  for (auto& table : colours.tables) table.set_gain(gain);
  const BoundarySearch first = search_once(bgr, prior, colours, s, s.search_range, gain);
  // The first pass searched along the prediction's normals, which are off where the prediction's shape is
  // wrong; short passes along the normals of what was found correct that.
  // A pass that cannot search (its narrower box off the frame) leaves what the passes before found.
  BoundarySearch out = first;
  for (int pass = 0; out.ok && s.search_refine_range > 0.0 && pass < s.search_refine_passes; ++pass) {
    BoundarySearch next = search_once(bgr, out.points, colours, s, s.search_refine_range, gain);
    if (!next.ok) break;
    out = std::move(next);
  }
  return out;
}

}  // namespace cmocap
