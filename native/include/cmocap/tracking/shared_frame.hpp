#pragma once
// The work every contour tracked in a frame shares, done once per frame however many contours there are: the
// colour and grey frame, the Lucas-Kanade pyramids, and the edge and corner maps (computed lazily in tiles,
// only near the contours). A sweep through a clip reuses three of these (a step's two frames and the next,
// loaded ahead), rebuilding the pyramids in place: fresh multi-megabyte buffers every frame cost more in page
// faults than building them does.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cmocap/images/frames.hpp"
#include "cmocap/tracking/brightness.hpp"
#include "cmocap/tracking/tiled_map.hpp"
#include "cmocap/tracking/working_scale.hpp"

namespace cmocap {

// Lucas-Kanade results of single corners (whole pixels) tracked from another frame into this one and back:
// contours whose regions overlap pick the same corners, and each corner is tracked once. Thread-safe.
struct CornerFlow {
  cv::Point2f forward;   // where the corner went
  cv::Point2f backward;  // where tracking it back from there ended
  bool ok = false;       // both directions converged
};

class CornerFlows {
 public:
  // `guess`: the offset (whole px) LK started the corner from; each guess has its own flow.
  bool find(cv::Point2f corner, CornerFlow& flow, cv::Point guess = {}) const;
  void insert(cv::Point2f corner, const CornerFlow& flow, cv::Point guess = {});

 private:
  static uint64_t key(cv::Point2f corner, cv::Point guess);
  mutable std::mutex mutex_;
  std::unordered_map<uint64_t, CornerFlow> flows_;
};

// The LK settings a flow depends on.
struct LkParameters {
  int window, levels, iterations;
  double epsilon;
  bool operator<(const LkParameters& o) const {
    return std::tie(window, levels, iterations, epsilon) < std::tie(o.window, o.levels, o.iterations, o.epsilon);
  }
};

class SharedFrame {
 public:
  // Makes this the data of frame `index` (throws OutOfRange outside the clip), at the working scale
  // (scaled down by area averaging unless it is the identity). Pyramids built for the previous frame keep
  // their buffers.
  void load(FrameProvider& frames, int index, const WorkingScale& scale = {});
  int index() const { return index_; }
  const cv::Mat& bgr() const { return bgr_; }
  const cv::Mat& grey() const { return grey_; }
  // The grey image the motion prediction works on (its corners, LK and coarse match), and the scale from its
  // pixels to the working image's: the clip's own pixels when the working image is scaled up from them (an LK
  // window in working px would see too little of the clip's detail to pin the motion along an edge:
  // docs/benchmarks.md, "Small clips"), else the working grey itself (identity).
  const cv::Mat& motion_grey() const { return motion_grey_; }
  const WorkingScale& scale() const { return scale_; }  // from the clip's pixels to the working image's
  const WorkingScale& motion_scale() const { return motion_scale_; }

  // The LK pyramid (cv::buildOpticalFlowPyramid, with derivatives) of the motion grey for a window side (px)
  // and level count, built on first use in this frame. These three are thread-safe.
  const std::vector<cv::Mat>& pyramid(int window, int levels);
  // The snake's edge map (compute_edge_tile) for a smoothing sigma (px) and full-strength contrast.
  const TiledMap& edge_map(double sigma, double contrast);
  // The corner-strength map (compute_corner_tile) of the motion grey for a block size, px.
  const TiledMap& corner_map(int block_size);
  // The corners already tracked from frame `from` into this one with these LK settings.
  CornerFlows& flows_from(int from, const LkParameters& lk);
  // The colour frame shrunk for brightness estimates (brightness.hpp, coarse_colour), made on first use.
  cv::Mat coarse_colour();
  // How much brighter this frame is than `from` per channel (estimate_gains), computed once per pair of frames.
  Gains gain_from(SharedFrame& from);

 private:
  struct Pyramid {
    int index = -1;  // the frame it was built for
    std::vector<cv::Mat> levels;
  };
  int index_ = -1;
  cv::Mat bgr_, grey_, motion_grey_;
  WorkingScale scale_, motion_scale_;
  cv::Mat scaled_bgr_, scaled_grey_;  // own buffers of the scaled-down frame, reused
  std::mutex mutex_;
  std::map<std::pair<int, int>, Pyramid> pyramids_;
  std::map<std::pair<double, double>, std::unique_ptr<TiledMap>> edges_;
  std::map<int, std::unique_ptr<TiledMap>> corners_;
  std::map<std::pair<int, LkParameters>, std::unique_ptr<CornerFlows>> flows_;
  cv::Mat coarse_;
  std::map<int, Gains> gains_;  // by the other frame's index
};

// The two frames of a step and the next one (loaded ahead while the step runs), reused along a sweep:
// asking for a frame loads it into a slot holding neither of the frames to keep.
class SharedFrames {
 public:
  SharedFrames(FrameProvider& frames, const WorkingScale& scale) : frames_(frames), scale_(scale) {}
  explicit SharedFrames(FrameProvider& frames) : SharedFrames(frames, WorkingScale{frames.frame_size()}) {}
  // The shared data of frame `index`, loaded if needed without evicting frames `keep` and `keep_too`.
  // Not thread-safe (the frames it returns are).
  SharedFrame& get(int index, int keep = -1, int keep_too = -1);
  const WorkingScale& scale() const { return scale_; }

 private:
  FrameProvider& frames_;
  WorkingScale scale_;
  SharedFrame slots_[3];
};

}  // namespace cmocap
