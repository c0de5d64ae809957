#include "cmocap/tracking/motion.hpp"

#include "cmocap/tracking/corners.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace cmocap {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A homography that keeps the contour's area within a factor of 2, does not flip it, and keeps its
// perspective divisor within [0.5, 2] over the box lo..hi it moves (near 0 it would throw points far off,
// or through infinity).
bool plausible(const cv::Mat& h, glm::dvec2 lo, glm::dvec2 hi) {
  if (h.empty()) return false;
  const double det = h.at<double>(0, 0) * h.at<double>(1, 1) - h.at<double>(0, 1) * h.at<double>(1, 0);
  if (!(det > 0.5 && det < 2.0 && std::abs(h.at<double>(2, 0)) < 1e-3 && std::abs(h.at<double>(2, 1)) < 1e-3)) return false;
  for (double x : {lo.x, hi.x})
    for (double y : {lo.y, hi.y}) {
      const double w = h.at<double>(2, 0) * x + h.at<double>(2, 1) * y + h.at<double>(2, 2);
      if (!(w >= 0.5 && w <= 2.0)) return false;
    }
  return true;
}

glm::dvec2 apply(const cv::Mat& h, glm::dvec2 p) {
  const double w = h.at<double>(2, 0) * p.x + h.at<double>(2, 1) * p.y + h.at<double>(2, 2);
  return {(h.at<double>(0, 0) * p.x + h.at<double>(0, 1) * p.y + h.at<double>(0, 2)) / w,
          (h.at<double>(1, 0) * p.x + h.at<double>(1, 1) * p.y + h.at<double>(1, 2)) / w};
}

// Where a contour's motion corners are picked: its box, and a mask of the inside of a closed contour
// (outside is background moving its own way) or both sides of an open one. Empty roi: too small.
std::pair<cv::Rect, cv::Mat> corner_region(const Points& points, bool closed, const TrackSettings& s, cv::Size size) {
  const cv::Rect roi = contour_box(points, s.feature_band + 2.0, size);
  if (roi.width < 3 || roi.height < 3) return {};
  return {roi, contour_region_mask(points, closed, closed ? 0.0 : s.feature_band, roi)};
}

// How far tracking the corner back from where LK took it ends from the corner, px (infinite where LK failed).
double fb_error(const CornerFlow& flow, cv::Point2f corner) {
  return flow.ok ? std::hypot(flow.backward.x - corner.x, flow.backward.y - corner.y) : INFINITY;
}

// The contour's shift from `from` to `to` (`points` and the shift in motion px) found by matching its inside
// (shrunk 4x) over a window reaching settings.coarse_match_reach px each way: where LK from rest finds too
// little, the motion went beyond its pyramid's reach.
cv::Point coarse_shift(SharedFrame& from, SharedFrame& to, const Points& points, bool closed, const TrackSettings& s) {
  constexpr int kShrink = 4;
  const int reach = s.coarse_match_reach;
  const cv::Size size = from.motion_grey().size();
  auto [roi, mask] = corner_region(points, closed, s, size);
  if (roi.width < 4 * kShrink || roi.height < 4 * kShrink) return {};
  const cv::Rect area = cv::Rect(roi.x - reach, roi.y - reach, roi.width + 2 * reach, roi.height + 2 * reach) &
                        cv::Rect(cv::Point(), size);
  cv::Mat templ, templ_mask, search, score;
  cv::resize(from.motion_grey()(roi), templ, cv::Size(), 1.0 / kShrink, 1.0 / kShrink, cv::INTER_AREA);
  cv::resize(mask, templ_mask, templ.size(), 0, 0, cv::INTER_AREA);
  cv::resize(to.motion_grey()(area), search, cv::Size(), 1.0 / kShrink, 1.0 / kShrink, cv::INTER_AREA);
  if (search.cols < templ.cols || search.rows < templ.rows || cv::countNonZero(templ_mask) < 16) return {};
  templ.convertTo(templ, CV_32F);
  search.convertTo(search, CV_32F);
  templ_mask.convertTo(templ_mask, CV_32F, 1.0 / 255.0);
  cv::matchTemplate(search, templ, score, cv::TM_SQDIFF, templ_mask);
  cv::Point best;
  cv::minMaxLoc(score, nullptr, nullptr, &best, nullptr);
  const cv::Point at = area.tl() + best * kShrink;
  return at - roi.tl();
}

// motion_corners of `points` in the motion grey's pixels.
std::vector<cv::Point2f> motion_corners_px(SharedFrame& from, const Points& points, bool closed, const TrackSettings& s) {
  auto [roi, mask] = corner_region(points, closed, s, from.motion_grey().size());
  if (roi.empty()) return {};
  // 2 px in from the outline (a round-capped line over it: the cost of the outline, not of the region).
  if (closed) cv::polylines(mask, std::vector<std::vector<cv::Point>>{integer_polyline(points, roi.tl())}, true, 0, 5);
  // Shi-Tomasi corners (5 px blocks, quality 0.005 of the best, 4 px apart) from the frame's shared map.
  return select_corners(from.corner_map(5), roi, mask, s.max_corners, 0.005, 4.0);
}

}  // namespace

Points apply_motion(const cv::Mat& h, const Points& points) {
  Points out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = apply(h, points[i]);
  return out;
}

std::vector<cv::Point2f> motion_corners(SharedFrame& from, const Points& working_points, bool closed,
                                        const TrackSettings& s) {
  return motion_corners_px(from, from.motion_scale().to_clip(working_points), closed, s);
}

void warm_motion_corners(SharedFrame& frame, const Points& points, bool closed, const TrackSettings& s) {
  const auto region = corner_region(frame.motion_scale().to_clip(points), closed, s, frame.motion_grey().size());
  const cv::Rect& roi = region.first;
  if (roi.empty()) return;
  frame.corner_map(5).for_each_tile(roi, [](const cv::Mat&, cv::Rect) {},
                                    [&](cv::Rect part) { return cv::countNonZero(region.second(part - roi.tl())) > 0; });
}

std::vector<CornerFlow> track_corners(SharedFrame& from, SharedFrame& to, const std::vector<cv::Point2f>& corners,
                                      const TrackSettings& s, cv::Point guess) {
  CornerFlows& cache = to.flows_from(from.index(), {s.lk_window, s.lk_levels, s.lk_iterations, s.lk_epsilon});
  std::vector<CornerFlow> flows(corners.size());
  std::vector<cv::Point2f> missing;
  std::vector<size_t> slot;
  for (size_t k = 0; k < corners.size(); ++k)
    if (!cache.find(corners[k], flows[k], guess)) missing.push_back(corners[k]), slot.push_back(k);
  if (missing.empty()) return flows;
  const cv::Size window(s.lk_window, s.lk_window);
  const cv::TermCriteria term(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, s.lk_iterations, s.lk_epsilon);
  std::vector<cv::Point2f> forward, backward = missing;
  std::vector<uchar> ok_f, ok_b;
  std::vector<float> err;
  const std::vector<cv::Mat>& from_pyramid = from.pyramid(s.lk_window, s.lk_levels);
  const std::vector<cv::Mat>& to_pyramid = to.pyramid(s.lk_window, s.lk_levels);
  // Started at corner + guess (from rest, the corner itself: what LK starts from without an initial flow).
  for (const cv::Point2f& c : missing) forward.push_back(c + cv::Point2f(guess));
  cv::calcOpticalFlowPyrLK(from_pyramid, to_pyramid, missing, forward, ok_f, err, window, s.lk_levels, term,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  cv::calcOpticalFlowPyrLK(to_pyramid, from_pyramid, forward, backward, ok_b, err, window, s.lk_levels, term,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  for (size_t j = 0; j < missing.size(); ++j) {
    flows[slot[j]] = {forward[j], backward[j], ok_f[j] && ok_b[j]};
    cache.insert(missing[j], flows[slot[j]], guess);
  }
  return flows;
}

namespace {

// predict_motion in the motion grey's pixels (`points` and `corners` in them).
MotionEstimate predict_motion_px(SharedFrame& from, SharedFrame& to, const Points& points, bool closed,
                                 const TrackSettings& s, const std::vector<cv::Point2f>& corners) {
  MotionEstimate est;
  est.points = points;
  if (corners.empty()) return est;
  // Forward and back with LK; corners another contour already tracked between these frames are reused.
  std::vector<CornerFlow> flows = track_corners(from, to, corners, s);
  // Few corners checked back: the motion went beyond LK's reach from rest (a fast animal, a few frames
  // apart). LK again from the contour's shift found by a coarse match of its inside; each corner keeps the
  // track that checks back better. (Tracking again only those that did not check back lost more runs with
  // posts in front: docs/benchmarks.md, "Fast motion".)
  double checked = 0.0;
  for (size_t k = 0; k < corners.size(); ++k) checked += fb_error(flows[k], corners[k]) <= s.fb_threshold;
  if (s.coarse_match_reach > 0 && checked < s.coarse_match_below * static_cast<double>(corners.size())) {
    const cv::Point shift = coarse_shift(from, to, points, closed, s);
    if (shift != cv::Point()) {
      const std::vector<CornerFlow> shifted = track_corners(from, to, corners, s, shift);
      for (size_t k = 0; k < corners.size(); ++k)
        if (fb_error(shifted[k], corners[k]) < fb_error(flows[k], corners[k])) flows[k] = shifted[k];
    }
  }

  std::vector<cv::Point2f> src, dst;
  for (size_t k = 0; k < corners.size(); ++k) {
    if (fb_error(flows[k], corners[k]) > s.fb_threshold) continue;
    src.push_back(corners[k]);
    dst.push_back(flows[k].forward);
  }
  est.tracked = static_cast<int>(src.size());
  if (src.empty()) return est;

  const auto [lo, hi] = bounding_box(points);
  // Global motion: homography when there are enough corners, else a similarity, else a translation.
  cv::Mat h;
  std::vector<uchar> inlier;
  if (src.size() >= 12) {
    h = cv::findHomography(src, dst, cv::RHO, s.ransac_threshold, inlier, 2000, 0.995);
    if (!plausible(h, lo, hi)) h.release();
  }
  if (h.empty() && src.size() >= 3) {
    const cv::Mat a = cv::estimateAffinePartial2D(src, dst, inlier, cv::RANSAC, s.ransac_threshold);
    if (!a.empty()) {
      h = cv::Mat::eye(3, 3, CV_64F);
      a.copyTo(h.rowRange(0, 2));
    }
  }
  if (h.empty()) {
    std::vector<double> dx, dy;
    for (size_t k = 0; k < src.size(); ++k) dx.push_back(dst[k].x - src[k].x), dy.push_back(dst[k].y - src[k].y);
    h = cv::Mat::eye(3, 3, CV_64F);
    h.at<double>(0, 2) = median(dx);
    h.at<double>(1, 2) = median(dy);
    inlier.assign(src.size(), 1);
  }
  est.inliers = static_cast<int>(std::count(inlier.begin(), inlier.end(), uchar(1)));
  est.global = h;

  // Local per-part residual: corners moving differently from the global fit (a leg) carry nearby points.
  std::vector<glm::dvec2> residual(src.size());
  for (size_t k = 0; k < src.size(); ++k)
    residual[k] = glm::dvec2(dst[k].x, dst[k].y) - apply(h, glm::dvec2(src[k].x, src[k].y));
  const double radius = s.local_radius * glm::length(hi - lo);
  const double inv2s2 = radius > 0.0 ? 1.0 / (2.0 * radius * radius) : 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    glm::dvec2 moved = apply(h, points[i]);
    if (radius > 0.0) {
      glm::dvec2 sum(0.0);
      double weight = 0.5;  // prior weight of the global fit where few corners are close
      for (size_t k = 0; k < src.size(); ++k) {
        const double dx = src[k].x - points[i].x, dy = src[k].y - points[i].y;
        const double d2 = dx * dx + dy * dy;
        if (d2 > 9.0 * radius * radius) continue;
        const double w = std::exp(-d2 * inv2s2);
        sum += w * residual[k];
        weight += w;
      }
      moved += sum / weight;
    }
    est.points[i] = moved;
  }
  return est;
}

}  // namespace

MotionEstimate predict_motion(SharedFrame& from, SharedFrame& to, const Points& working_points, bool closed,
                              const TrackSettings& s, const std::vector<cv::Point2f>* chosen) {
  const WorkingScale& scale = from.motion_scale();
  const Points points = scale.to_clip(working_points);
  MotionEstimate est =
      predict_motion_px(from, to, points, closed, s, chosen ? *chosen : motion_corners_px(from, points, closed, s));
  // Back from the motion grey's pixels to the working image's.
  if (scale.identity()) return est;
  est.points = scale.to_working(est.points);
  if (!est.global.empty()) {
    // x_working = sx (x + 0.5) - 0.5, as WorkingScale::to_working.
    const cv::Mat t =
        (cv::Mat_<double>(3, 3) << scale.sx, 0, 0.5 * scale.sx - 0.5, 0, scale.sy, 0.5 * scale.sy - 0.5, 0, 0, 1);
    est.global = t * est.global * t.inv();
  }
  return est;
}

}  // namespace cmocap
