#include "cmocap/tracking/tiled_map.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

namespace cmocap {

TiledMap::TiledMap(cv::Mat grey, int channels, int margin, Compute compute, int tile)
    : grey_(std::move(grey)),
      channels_(channels),
      margin_(margin),
      tile_(std::max(1, tile)),
      tiles_x_((grey_.cols + tile_ - 1) / tile_),
      tiles_y_((grey_.rows + tile_ - 1) / tile_),
      compute_(std::move(compute)),
      tiles_(static_cast<size_t>(tiles_x_) * static_cast<size_t>(tiles_y_)),
      once_(new std::once_flag[tiles_.size()]),
      ready_(new std::atomic<bool>[tiles_.size()]) {
  for (size_t k = 0; k < tiles_.size(); ++k) ready_[k].store(false, std::memory_order_relaxed);
}

const cv::Mat& TiledMap::tile(int tx, int ty) const {
  const size_t k = static_cast<size_t>(ty) * static_cast<size_t>(tiles_x_) + static_cast<size_t>(tx);
  if (ready_[k].load(std::memory_order_acquire)) return tiles_[k];
  std::call_once(once_[k], [&] {
    const cv::Rect frame(0, 0, grey_.cols, grey_.rows);
    const cv::Rect inner = cv::Rect(tx * tile_, ty * tile_, tile_, tile_) & frame;
    const cv::Rect padded = cv::Rect(inner.x - margin_, inner.y - margin_, inner.width + 2 * margin_,
                                     inner.height + 2 * margin_) & frame;
    // The padded cut is its own image (no pixels beyond it are read), so a tile is the same whatever else the
    // frame holds, and at the frame's border the filters see the border exactly as on the whole frame.
    cv::Mat cut = grey_(padded).clone();
    cv::Mat out;
    compute_(cut, inner - padded.tl(), out);
    CV_Assert(out.size() == inner.size() && out.type() == CV_32FC(channels_));
    tiles_[k] = out;
    ready_[k].store(true, std::memory_order_release);
  });
  return tiles_[k];
}

float TiledMap::at(int x, int y, int c) const {
  const cv::Mat& t = tile(x / tile_, y / tile_);
  return t.ptr<float>(y % tile_)[(x % tile_) * channels_ + c];
}

const float* TiledMap::pixel(int x, int y) const {
  const int tx = x / tile_, ty = y / tile_;
  return tile(tx, ty).ptr<float>(y - ty * tile_) + (x - tx * tile_) * channels_;
}

TiledMap::Taps TiledMap::taps(double x, double y) const {
  const double cx = std::clamp(x, 0.0, grey_.cols - 1.0), cy = std::clamp(y, 0.0, grey_.rows - 1.0);
  const int x0 = static_cast<int>(cx), y0 = static_cast<int>(cy);
  const int x1 = std::min(x0 + 1, grey_.cols - 1), y1 = std::min(y0 + 1, grey_.rows - 1);
  return {{pixel(x0, y0), pixel(x1, y0), pixel(x0, y1), pixel(x1, y1)}, cx - x0, cy - y0};
}

float TiledMap::Taps::blend(int c) const {
  const double top = (1 - ax) * p[0][c] + ax * p[1][c];
  const double bottom = (1 - ax) * p[2][c] + ax * p[3][c];
  return static_cast<float>((1 - ay) * top + ay * bottom);
}

void TiledMap::bilinear(double x, double y, float* out) const {
  const Taps t = taps(x, y);
  for (int c = 0; c < channels_; ++c) out[c] = t.blend(c);
}

float TiledMap::bilinear(double x, double y, int c) const { return taps(x, y).blend(c); }

void TiledMap::for_each_tile(cv::Rect box, const std::function<void(const cv::Mat&, cv::Rect)>& visit,
                             const std::function<bool(cv::Rect)>& wanted) const {
  for (int ty = box.y / tile_; ty <= (box.br().y - 1) / tile_; ++ty)
    for (int tx = box.x / tile_; tx <= (box.br().x - 1) / tile_; ++tx) {
      const cv::Rect part = cv::Rect(tx * tile_, ty * tile_, tile_, tile_) & box;
      if (wanted && !wanted(part)) continue;
      visit(tile(tx, ty)(part - cv::Point(tx * tile_, ty * tile_)), part);
    }
}

void TiledMap::copy(cv::Rect box, int c, cv::Mat& out) const {
  out.create(box.size(), CV_32F);
  for_each_tile(box, [&](const cv::Mat& values, cv::Rect part) {
    cv::Mat dst = out(part - box.tl());
    const int from_to[] = {c, 0};
    cv::mixChannels(&values, 1, &dst, 1, from_to, 1);
  });
}

int TiledMap::computed_tiles() const {
  return static_cast<int>(std::count_if(tiles_.begin(), tiles_.end(), [](const cv::Mat& t) { return !t.empty(); }));
}

}  // namespace cmocap
