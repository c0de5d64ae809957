#pragma once
// Synthetic frames with known motion for the tracking tests.

#include <algorithm>
#include <cmath>
#include <vector>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "cmocap/contours/contour.hpp"

namespace tracking_scenes {

// A closed contour of n points evenly around the circle of radius r about c.
inline cmocap::Points circle(glm::dvec2 c, double r, int n) {
  cmocap::Points p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    p.emplace_back(c.x + r * std::cos(a), c.y + r * std::sin(a));
  }
  return p;
}

// Smooth random texture of the given mean colour (BGR), reproducible from `seed`.
inline cv::Mat texture(cv::Size size, cv::Scalar mean, double amplitude, int seed) {
  cv::RNG rng(static_cast<uint64_t>(seed));
  cv::Mat noise(size, CV_32FC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(), 2.0);
  cv::normalize(noise, noise, -1.0, 1.0, cv::NORM_MINMAX);
  cv::Mat out;
  noise.convertTo(out, CV_8UC3, amplitude, 0.0);
  cv::Mat img(size, CV_32FC3, mean);
  img += noise * amplitude;
  img.convertTo(out, CV_8UC3);
  return out;
}

// `background` with a disc of `radius` px at (cx, cy) painted from `skin` (same size), its rim anti-aliased
// over one px.
inline cv::Mat paint_disc(const cv::Mat& background, const cv::Mat& skin, double cx, double cy, double radius) {
  cv::Mat out = background.clone();
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const double alpha = std::clamp(radius + 0.5 - std::hypot(x - cx, y - cy), 0.0, 1.0);
      cv::Vec3b& o = out.at<cv::Vec3b>(y, x);
      const cv::Vec3b& s = skin.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) o[k] = cv::saturate_cast<uchar>(alpha * s[k] + (1.0 - alpha) * o[k]);
    }
  return out;
}

// `background` with a disc of `radius` px at `to` painted from `skin` moved by to - from: the disc's texture
// moves with it (LK can follow it).
inline cv::Mat paint_moved_disc(const cv::Mat& background, const cv::Mat& skin, glm::dvec2 from, glm::dvec2 to, double radius) {
  cv::Mat moved;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, to.x - from.x, 0, 1, to.y - from.y);
  cv::warpAffine(skin, moved, shift, skin.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return paint_disc(background, moved, to.x, to.y, radius);
}

// `count` frames of `size` of a blue textured disc of `radius` px centred at centre(t) in frame t, over a
// yellowish textured background, the disc's texture moving with it.
template <typename Centre>
std::vector<cv::Mat> moving_disc_frames(cv::Size size, double radius, const Centre& centre, int count) {
  const cv::Mat background = texture(size, {170, 160, 60}, 40.0, 1);
  const cv::Mat skin = texture(size, {40, 70, 190}, 60.0, 2);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < count; ++t) frames.push_back(paint_moved_disc(background, skin, centre(0), centre(t), radius));
  return frames;
}

}  // namespace tracking_scenes
