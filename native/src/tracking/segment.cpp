#include "cmocap/tracking/segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/tracking/assign.hpp"
#include "cmocap/tracking/boundary_search.hpp"
#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/regions.hpp"

namespace cmocap {

// At a key reached while tracking, the object's colours learned there count this much and those known before
// the rest, so each earlier key's weight halves with every later one (docs/benchmarks.md, "Keys drawn across
// something in front").
constexpr double kKeyColourShare = 0.5;

namespace {

// GrabCut seeds its k-means from OpenCV's thread RNG: a fixed seed makes tracking reproducible, and the
// caller's RNG state is put back afterwards.
class FixedRng {
 public:
  FixedRng() : saved_(cv::theRNG().state) { cv::theRNG().state = 0x5eed; }
  ~FixedRng() { cv::theRNG().state = saved_; }
  FixedRng(const FixedRng&) = delete;
  FixedRng& operator=(const FixedRng&) = delete;

 private:
  uint64_t saved_;
};



cv::Mat filled(const Points& points, cv::Rect roi) {
  cv::Mat inside = cv::Mat::zeros(roi.size(), CV_8U);
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{integer_polyline(points, roi.tl())}, 255);
  return inside;
}

// GrabCut's Gaussian mixtures for the pixels labelled foreground and background in `labels` (GC_* values).
bool learn_models(const cv::Mat& image, const cv::Mat& labels, cv::Mat& background, cv::Mat& foreground) {
  const int fg = cv::countNonZero((labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD));
  if (fg < 16 || labels.total() - static_cast<size_t>(fg) < 16) return false;
  cv::Mat copy = labels.clone();
  const FixedRng seed;
  try {
    cv::grabCut(image, copy, cv::Rect(), background, foreground, 0, cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception&) {
    return false;  // too few distinct colours for the mixtures (e.g. a flat image)
  }
  return true;
}

}  // namespace

AppearanceModel learn_appearance(const cv::Mat& bgr, const Points& points, const TrackSettings& s,
                                 const AppearanceModel* earlier) {
  AppearanceModel model;
  if (!s.graph_cut) {
    model.colours = learn_boundary_colours(bgr, points, s);
    // Blended only when binned alike (faded footage may stretch its colours differently at each key).
    if (earlier && !earlier->colours.empty() && !model.colours.empty() && earlier->colours.stretch == model.colours.stretch)
      cv::addWeighted(earlier->colours.inside, 1.0 - kKeyColourShare, model.colours.inside, kKeyColourShare, 0.0,
                      model.colours.inside);
    model.object_ratio = LogRatioTable(model.colours, std::numeric_limits<float>::max());
    if (s.local_colours && !model.colours.empty()) model.local = learn_boundary_local_colours(bgr, points, model.colours);
    return model;
  }
  const cv::Rect box = contour_box(points, 4.0, bgr.size());
  if (box.width < 8 || box.height < 8) return model;
  const Workspace ws = make_workspace(bgr, box, s.segment_max_pixels, cv::INTER_AREA);
  const cv::Rect roi(0, 0, ws.image.cols, ws.image.rows);
  cv::Mat inside;
  cv::erode(filled(ws.to_local(points), roi), inside, disc_element(1.0));  // boundary pixels mix both colours
  cv::Mat labels(roi.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  labels.setTo(cv::GC_FGD, inside);
  cv::Mat background;
  if (!learn_models(ws.image, labels, background, model.foreground)) model.foreground.release();
  return model;
}

Refinement refine_by_segmentation(const cv::Mat& bgr, const Points& predicted, const AppearanceModel& model,
                                  const TrackSettings& s, const Gains& gain) {
  Refinement out;
  out.points = predicted;
  if (!s.graph_cut) {
    const BoundarySearch b = search_boundary(bgr, predicted, model.colours, s, gain, &model.local);
    return {b.points, b.agreement, b.ok};
  }
  const double band_px = std::max(1.0, s.segment_band);
  const cv::Rect box = contour_box(predicted, 2.0 * band_px + 8.0, bgr.size());
  if (box.width < 8 || box.height < 8) return out;
  // Large boxes (high resolution, big subjects) are segmented at reduced resolution: the boundary is then
  // found to a fraction of the box, which is all the assignment needs, at a bounded cost.
  const Workspace ws = make_workspace(bgr, box, s.segment_max_pixels, cv::INTER_AREA);
  const Points local = ws.to_local(predicted);
  const double band = std::max(1.0, band_px * ws.scale);
  const cv::Rect roi(0, 0, ws.image.cols, ws.image.rows);
  const cv::Mat image = undo_gain(ws.image, gain);

  const cv::Mat inside = filled(local, roi);
  cv::Mat grown, shrunk;
  cv::dilate(inside, grown, disc_element(band));
  cv::erode(inside, shrunk, disc_element(band));
  cv::Mat labels(roi.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  labels.setTo(cv::GC_PR_BGD, grown);
  labels.setTo(cv::GC_PR_FGD, inside);
  labels.setTo(cv::GC_FGD, shrunk);
  const int fg_seeds = cv::countNonZero(inside), bg_seeds = roi.area() - fg_seeds;
  if (fg_seeds < 16 || bg_seeds < 16) return out;

  cv::Mat bgd_model, fgd_model;
  const FixedRng seed;
  try {
    if (model.foreground.empty()) {
      cv::grabCut(image, labels, cv::Rect(), bgd_model, fgd_model, std::max(1, s.grabcut_iterations),
                  cv::GC_INIT_WITH_MASK);
    } else {
      // Background colours from this frame, only from pixels well outside the prediction; the inside's from
      // the model. Both stay fixed during the cut.
      cv::Mat learn(roi.size(), CV_8U, cv::Scalar(cv::GC_BGD)), unused;
      learn.setTo(cv::GC_FGD, grown);
      if (!learn_models(image, learn, bgd_model, unused)) return out;
      fgd_model = model.foreground.clone();
      cv::grabCut(image, labels, cv::Rect(), bgd_model, fgd_model, 1, cv::GC_EVAL_FREEZE_MODEL);
    }
  } catch (const cv::Exception&) {
    return out;  // degenerate colour statistics (e.g. a flat image): keep the prediction
  }
  cv::Mat fg = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
  cv::morphologyEx(fg, fg, cv::MORPH_OPEN, disc_element(1.0));

  std::vector<std::vector<cv::Point>> blobs;
  cv::findContours(fg, blobs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  // The blob that overlaps the prediction most is the object; others are look-alike background.
  double best_iou = 0.0;
  int best = -1;
  for (size_t k = 0; k < blobs.size(); ++k) {
    if (blobs[k].size() < 3) continue;
    cv::Mat blob = cv::Mat::zeros(roi.size(), CV_8U);
    cv::drawContours(blob, blobs, static_cast<int>(k), 255, cv::FILLED);
    const double both = cv::countNonZero(blob & inside), either = cv::countNonZero(blob | inside);
    const double iou = either > 0 ? both / either : 0.0;
    if (iou > best_iou) best_iou = iou, best = static_cast<int>(k);
  }
  // A segmentation that disagrees wildly with the prediction (lost the object, bled into the background) is
  // less likely right than the motion prediction.
  if (best < 0 || best_iou < s.min_agreement) return out;
  Points boundary;
  boundary.reserve(blobs[best].size());
  for (const auto& p : blobs[best]) boundary.push_back(ws.to_image(p));
  if (boundary.size() < 3 || arc_length(boundary, true) <= 0.0) return out;
  out.points = assign_in_order(predicted, boundary, s.spacing_weight, s.even_spacing);
  // The segmented boundary runs through pixel centres: it only corrects what the prediction has wrong by
  // more than that precision, so sub-pixel predictions (rigid motion) stay as they are.
  for (size_t i = 0; i < predicted.size(); ++i) {
    const glm::dvec2 d = out.points[i] - predicted[i];
    const double len = glm::length(d);
    out.points[i] = len > s.segment_tolerance ? predicted[i] + d * (1.0 - s.segment_tolerance / len) : predicted[i];
  }
  out.agreement = best_iou;
  out.ok = true;
  return out;
}

}  // namespace cmocap
