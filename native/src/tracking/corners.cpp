#include "cmocap/tracking/corners.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cmocap {

int corner_map_margin(int block_size) { return block_size / 2 + 2; }  // the block and the 3x3 Sobel

void compute_corner_tile(const cv::Mat& padded, cv::Rect inner, int block_size, cv::Mat& out) {
  cv::Mat eig;
  cv::cornerMinEigenVal(padded, eig, block_size, 3);
  eig(inner).copyTo(out);
}

std::vector<cv::Point2f> select_corners(const TiledMap& strength, cv::Rect roi, const cv::Mat& mask, int max_corners,
                                        double quality, double min_distance) {
  std::vector<cv::Point2f> corners;
  if (roi.width < 3 || roi.height < 3 || max_corners <= 0) return corners;
  // Scratch images kept per thread and only ever grown: fresh multi-megabyte buffers per contour and frame
  // cost more in page faults than the work done in them.
  thread_local cv::Mat eig_buffer, dilated_buffer;
  for (cv::Mat* b : {&eig_buffer, &dilated_buffer})
    if (b->rows < roi.height || b->cols < roi.width)
      b->create(std::max(b->rows, roi.height), std::max(b->cols, roi.width), CV_32F);
  cv::Mat eig = eig_buffer(cv::Rect(0, 0, roi.width, roi.height));
  cv::Mat dilated = dilated_buffer(cv::Rect(0, 0, roi.width, roi.height));
  strength.copy(roi, 0, eig);
  double best = 0.0;
  cv::minMaxLoc(eig, nullptr, &best, nullptr, nullptr, mask);
  cv::threshold(eig, eig, best * quality, 0, cv::THRESH_TOZERO);
  cv::dilate(eig, dilated, cv::Mat());

  struct Candidate {
    float value;
    int x, y;
  };
  std::vector<Candidate> candidates;
  for (int y = 1; y < roi.height - 1; ++y) {
    const float* e = eig.ptr<float>(y);
    const float* d = dilated.ptr<float>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 1; x < roi.width - 1; ++x)
      if (e[x] != 0.0f && e[x] == d[x] && m[x]) candidates.push_back({e[x], x, y});
  }
  // Strongest first; equal strengths in reverse scan order, as OpenCV's sort by address does. Only as many
  // are sorted as the minimum distance is likely to need (sorting all local maxima of a big region costs
  // more than the rest together); the remainder is sorted only if those run out.
  const auto stronger = [](const Candidate& a, const Candidate& b) {
    if (a.value != b.value) return a.value > b.value;
    return a.y != b.y ? a.y > b.y : a.x > b.x;
  };
  const size_t head = std::min(candidates.size(), static_cast<size_t>(max_corners) * 8);
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<long>(head), candidates.end(), stronger);
  bool sorted_all = head == candidates.size();

  // Minimum distance through a grid of cells of that size: only the neighbouring cells can hold a conflict.
  const int cell = std::max(1, static_cast<int>(std::lround(min_distance)));
  const int gw = (roi.width + cell - 1) / cell, gh = (roi.height + cell - 1) / cell;
  std::vector<std::vector<cv::Point>> grid(static_cast<size_t>(gw) * static_cast<size_t>(gh));
  const double d2 = min_distance * min_distance;
  for (size_t k = 0; k < candidates.size(); ++k) {
    if (static_cast<int>(corners.size()) >= max_corners) break;
    if (k == head && !sorted_all) {
      std::sort(candidates.begin() + static_cast<long>(head), candidates.end(), stronger);
      sorted_all = true;
    }
    const Candidate& c = candidates[k];
    const int cx = c.x / cell, cy = c.y / cell;
    bool free = true;
    if (min_distance >= 1.0)
      for (int yy = std::max(0, cy - 1); free && yy <= std::min(gh - 1, cy + 1); ++yy)
        for (int xx = std::max(0, cx - 1); free && xx <= std::min(gw - 1, cx + 1); ++xx)
          for (const cv::Point& p : grid[static_cast<size_t>(yy) * static_cast<size_t>(gw) + static_cast<size_t>(xx)]) {
            const double dx = p.x - c.x, dy = p.y - c.y;
            if (dx * dx + dy * dy < d2) {
              free = false;
              break;
            }
          }
    if (!free) continue;
    grid[static_cast<size_t>(cy) * static_cast<size_t>(gw) + static_cast<size_t>(cx)].push_back({c.x, c.y});
    corners.emplace_back(static_cast<float>(c.x + roi.x), static_cast<float>(c.y + roi.y));
  }
  return corners;
}

}  // namespace cmocap
