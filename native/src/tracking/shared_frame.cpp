#include "cmocap/tracking/shared_frame.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/corners.hpp"
#include "cmocap/tracking/edge_forces.hpp"

namespace cmocap {

namespace {
// Tile sides, px: corner maps cover a contour's whole inside, edge maps only the pixels near its points.
constexpr int kCornerTile = 64, kEdgeTile = 64;
}  // namespace

void SharedFrame::load(FrameProvider& frames, int index, const WorkingScale& scale) {
  check_frame_index(index, frames.frame_count());
  const std::lock_guard<std::mutex> lock(mutex_);
  // The maps hold the grey frame: released first, so that a scaled frame's buffers can be reused.
  edges_.clear();
  corners_.clear();
  flows_.clear();
  coarse_.release();
  gains_.clear();
  bgr_.release();
  grey_.release();
  motion_grey_.release();
  index_ = -1;  // until loaded: a load that throws leaves an empty slot, not a stale one
  if (scale.identity()) {
    // Read-only views of the provider's images: no copies (the reference counts keep them alive).
    bgr_ = frames.frame(index);
    grey_ = frames.grey(index);
  } else {
    // Area averaging down (every clip pixel counts), bilinear up (area would repeat pixels, as nearest does).
    const int interpolation = scale.sx < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR;
    cv::resize(frames.frame(index), scaled_bgr_, scale.size, 0.0, 0.0, interpolation);
    cv::cvtColor(scaled_bgr_, scaled_grey_, cv::COLOR_BGR2GRAY);
    bgr_ = scaled_bgr_;
    grey_ = scaled_grey_;
  }
  const bool scaled_up = scale.sx > 1.0 || scale.sy > 1.0;
  motion_grey_ = scaled_up ? frames.grey(index) : grey_;
  motion_scale_ = scaled_up ? scale : WorkingScale{grey_.size()};
  scale_ = scale.size.empty() ? WorkingScale{grey_.size()} : scale;
  index_ = index;
}

const std::vector<cv::Mat>& SharedFrame::pyramid(int window, int levels) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Pyramid& p = pyramids_[{window, levels}];
  if (p.index != index_) {
    cv::buildOpticalFlowPyramid(motion_grey_, p.levels, cv::Size(window, window), levels);
    p.index = index_;
  }
  return p.levels;
}

const TiledMap& SharedFrame::edge_map(double sigma, double contrast) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<TiledMap>& map = edges_[{sigma, contrast}];
  if (!map)
    map = std::make_unique<TiledMap>(grey_, 3, edge_map_margin(sigma), [sigma, contrast](const cv::Mat& padded, cv::Rect inner, cv::Mat& out) {
      compute_edge_tile(padded, inner, sigma, contrast, out);
    }, kEdgeTile);
  return *map;
}

const TiledMap& SharedFrame::corner_map(int block_size) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<TiledMap>& map = corners_[block_size];
  if (!map)
    map = std::make_unique<TiledMap>(motion_grey_, 2, corner_map_margin(block_size), [block_size](const cv::Mat& padded, cv::Rect inner, cv::Mat& out) {
      compute_corner_tile(padded, inner, block_size, out);
    }, kCornerTile);
  return *map;
}

CornerFlows& SharedFrame::flows_from(int from, const LkParameters& lk) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<CornerFlows>& flows = flows_[{from, lk}];
  if (!flows) flows = std::make_unique<CornerFlows>();
  return *flows;
}

cv::Mat SharedFrame::coarse_colour() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (coarse_.empty()) coarse_ = cmocap::coarse_colour(bgr_);
  return coarse_;
}

Gains SharedFrame::gain_from(SharedFrame& from) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = gains_.find(from.index());
    if (found != gains_.end()) return found->second;
  }
  // Both coarse frames taken under their own locks, the estimate under none (two contours may ask at once:
  // they compute the same value).
  const Gains gain = estimate_gains(from.coarse_colour(), coarse_colour());
  const std::lock_guard<std::mutex> lock(mutex_);
  gains_[from.index()] = gain;
  return gain;
}

uint64_t CornerFlows::key(cv::Point2f corner, cv::Point guess) {
  // 16 bits each: corners lie in the frame (under 65 536 px), guesses within +-32 768 px.
  const auto field = [](long v) { return static_cast<uint64_t>(static_cast<uint16_t>(v)); };
  return field(std::lround(corner.x)) << 48 | field(std::lround(corner.y)) << 32 | field(guess.x + 32768) << 16 |
         field(guess.y + 32768);
}

bool CornerFlows::find(cv::Point2f corner, CornerFlow& flow, cv::Point guess) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto found = flows_.find(key(corner, guess));
  if (found == flows_.end()) return false;
  flow = found->second;
  return true;
}

void CornerFlows::insert(cv::Point2f corner, const CornerFlow& flow, cv::Point guess) {
  const std::lock_guard<std::mutex> lock(mutex_);
  flows_.emplace(key(corner, guess), flow);
}

SharedFrame& SharedFrames::get(int index, int keep, int keep_too) {
  for (SharedFrame& s : slots_)
    if (s.index() == index) return s;
  // Three slots, at most two kept: one is always free to load into (an empty one first).
  SharedFrame* free = nullptr;
  for (SharedFrame& s : slots_)
    if ((s.index() != keep && s.index() != keep_too) || s.index() < 0)
      if (!free || s.index() < 0) free = &s;
  free->load(frames_, index, scale_);
  return *free;
}

}  // namespace cmocap
