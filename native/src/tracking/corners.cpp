#include "cmocap/tracking/corners.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cmocap {

// The block, the 3x3 Sobel and the 3x3 neighbourhood of the local maxima.
int corner_map_margin(int block_size) { return block_size / 2 + 3; }

void compute_corner_tile(const cv::Mat& padded, cv::Rect inner, int block_size, cv::Mat& out) {
  cv::Mat eig, dilated, flags;
  cv::cornerMinEigenVal(padded, eig, block_size, 3);
  cv::dilate(eig, dilated, cv::Mat());
  cv::compare(eig, dilated, flags, cv::CMP_GE);  // 255 where no neighbour is stronger
  // Channel 1: columns from each pixel to the row's next local maximum (0 on one, to the row's end when there
  // is none), so that a contour's selection steps from maximum to maximum instead of visiting every pixel.
  out.create(inner.size(), CV_32FC2);
  for (int y = 0; y < inner.height; ++y) {
    const float* e = eig.ptr<float>(y + inner.y) + inner.x;
    const uchar* f = flags.ptr<uchar>(y + inner.y) + inner.x;
    float* o = out.ptr<float>(y);
    int next = inner.width;
    for (int x = inner.width - 1; x >= 0; --x) {
      if (f[x]) next = x;
      o[2 * x] = e[x];
      o[2 * x + 1] = static_cast<float>(next - x);
    }
  }
}

std::vector<cv::Point2f> select_corners(const TiledMap& strength, cv::Rect roi, const cv::Mat& mask, int max_corners,
                                        double quality, double min_distance) {
  std::vector<cv::Point2f> corners;
  if (roi.width < 3 || roi.height < 3 || max_corners <= 0) return corners;
  // The map's local maxima under the mask, off the box's outermost pixels, visited from one to the next along
  // each row of the tiles the mask meets; the strongest of them sets the quality threshold (cv::goodFeaturesToTrack
  // takes the strongest masked pixel, which is the same but where a stronger neighbour lies outside the mask).
  // A pixel above the threshold is a local maximum of the thresholded map exactly when it is one of the map, so
  // the frame's shared map serves every contour.
  struct Candidate {
    float value;
    int x, y;
  };
  std::vector<Candidate> candidates;
  float best = 0.0f;
  const auto masked = [&](cv::Rect part) { return cv::countNonZero(mask(part - roi.tl())) > 0; };
  strength.for_each_tile(roi, [&](const cv::Mat& values, cv::Rect part) {
    for (int y = 0; y < part.height; ++y) {
      const int ry = part.y - roi.y + y, rx = part.x - roi.x;
      if (ry <= 0 || ry + 1 >= roi.height) continue;
      const float* v = values.ptr<float>(y);
      const uchar* m = mask.ptr<uchar>(ry) + rx;
      for (int x = static_cast<int>(v[1]); x < part.width;) {
        if (m[x] && v[2 * x] > 0.0f && rx + x > 0 && rx + x + 1 < roi.width) {
          best = std::max(best, v[2 * x]);
          candidates.push_back({v[2 * x], rx + x, ry});
        }
        if (++x < part.width) x += static_cast<int>(v[2 * x + 1]);
      }
    }
  }, masked);
  const double threshold = best * quality;
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(), [&](const Candidate& c) { return !(c.value > threshold); }),
                   candidates.end());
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
