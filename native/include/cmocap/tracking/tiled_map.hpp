#pragma once
// A per-pixel map of one frame (edge strength and its gradient, corner strength) computed lazily in square
// tiles, each from the frame's pixels around it: a contour pays only for the pixels near it, and contours
// that touch the same tiles share them. Values equal those of the map computed on the whole frame.
// Thread-safe: several contours may read and fill one map at once.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace cmocap {

class TiledMap {
 public:
  // Fills `out` (CV_32FC(channels), the size of `inner`) with the map's values on the pixels `inner` of
  // `padded`, the grey frame cut to `inner` grown by the margin (clipped at the frame's border).
  using Compute = std::function<void(const cv::Mat& padded, cv::Rect inner, cv::Mat& out)>;

  // `grey` is kept by reference count, not copied: it must not change while the map is used. `margin`,
  // px, is how far outside a tile the computation looks (its filters' reach); `tile` the tiles' side, px
  // (larger tiles: fewer calls of `compute`, more pixels computed that nobody reads).
  TiledMap(cv::Mat grey, int channels, int margin, Compute compute, int tile = 32);

  // The value of channel `c` at pixel (x, y), which must be inside the frame.
  float at(int x, int y, int c) const;
  // Bilinear interpolation of channel `c` at image point (x, y) (pixel centres at integers), clamped to the frame.
  float bilinear(double x, double y, int c) const;
  // The same for every channel at once, into out[0 .. channels) (one tile lookup per pixel, not per channel).
  void bilinear(double x, double y, float* out) const;
  // Copies channel `c` of the pixels `box` (inside the frame) into `out` (CV_32F, resized as needed).
  void copy(cv::Rect box, int c, cv::Mat& out) const;
  // Calls visit(values, part) for each tile meeting `box` (inside the frame): `part` the image pixels of the
  // tile inside the box, `values` (CV_32FC(channels)) the map on exactly those pixels.
  // With `wanted`, tiles whose part it rejects are skipped (and not computed).
  void for_each_tile(cv::Rect box, const std::function<void(const cv::Mat& values, cv::Rect part)>& visit,
                     const std::function<bool(cv::Rect part)>& wanted = {}) const;

  cv::Size size() const { return grey_.size(); }
  int channels() const { return channels_; }
  // Tiles computed so far (for tests and benchmarks).
  int computed_tiles() const;

 private:
  const cv::Mat& tile(int tx, int ty) const;
  const float* pixel(int x, int y) const;  // the channels of pixel (x, y), inside the frame
  // The four pixels around a point (clamped to the frame) and its place between them: every bilinear read.
  struct Taps {
    const float* p[4];  // (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    double ax, ay;
    float blend(int c) const;
  };
  Taps taps(double x, double y) const;

  cv::Mat grey_;
  int channels_, margin_, tile_, tiles_x_, tiles_y_;
  Compute compute_;
  mutable std::vector<cv::Mat> tiles_;
  mutable std::unique_ptr<std::once_flag[]> once_;
  // Set once a tile is computed: the fast path of every read (std::call_once costs more than a sample).
  mutable std::unique_ptr<std::atomic<bool>[]> ready_;
};

}  // namespace cmocap
