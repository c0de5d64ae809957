#include "cmocap/tracking/edge_forces.hpp"

#include "cmocap/images/gvf.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cmocap {

cv::Mat edge_strength(const cv::Mat& grey, double sigma, double contrast) {
  cv::Mat smooth, dx, dy, magnitude;
  grey.convertTo(smooth, CV_32F);
  if (sigma > 0.0) cv::GaussianBlur(smooth, smooth, cv::Size(), sigma);
  // Sobel's 3x3 kernel sums to 8 times the central difference per px.
  cv::Sobel(smooth, dx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(smooth, dy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(dx, dy, magnitude);
  magnitude *= 1.0 / std::max(contrast, 1e-6);
  cv::min(magnitude, 1.0, magnitude);
  return magnitude;
}

int edge_map_margin(double sigma) {
  // OpenCV's Gaussian kernel for float images reaches 4 sigma; each Sobel one more pixel; one spare.
  return static_cast<int>(std::lround(sigma * 4.0)) + 3;
}

void compute_edge_tile(const cv::Mat& padded, cv::Rect inner, double sigma, double contrast, cv::Mat& out) {
  const cv::Mat strength = edge_strength(padded, sigma, contrast);
  const ForceField field = gradient_field(strength, {});
  const cv::Mat planes[] = {strength(inner), field.fx(inner), field.fy(inner)};
  cv::merge(planes, 3, out);
}

ForceField gradient_field(const cv::Mat& energy, cv::Point2d origin) {
  ForceField field{cv::Mat(), cv::Mat(), origin};
  cv::Sobel(energy, field.fx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(energy, field.fy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  return field;
}

ForceField gradient_vector_flow(const cv::Mat& energy, cv::Point2d origin, double mu, int iterations) {
  // One GVF implementation serves the snake and the feature images shown to the user (images area).
  GvfSettings settings;
  settings.mu = std::min(mu, 0.25);
  settings.iterations = iterations;
  settings.levels = 1;  // the snake's field covers a band around the contour, not a whole frame
  std::vector<cv::Mat> uv;
  cv::split(compute_gvf(energy, settings), uv);
  return {uv[0], uv[1], origin};
}

cv::Point2d sample(const ForceField& field, double x, double y) {
  const double fx = x - field.origin.x, fy = y - field.origin.y;
  if (!(fx >= 0.0 && fy >= 0.0 && fx <= field.fx.cols - 1 && fy <= field.fx.rows - 1)) return {0.0, 0.0};
  const int x0 = std::min(static_cast<int>(fx), field.fx.cols - 2 < 0 ? 0 : field.fx.cols - 2);
  const int y0 = std::min(static_cast<int>(fy), field.fx.rows - 2 < 0 ? 0 : field.fx.rows - 2);
  const int x1 = std::min(x0 + 1, field.fx.cols - 1), y1 = std::min(y0 + 1, field.fx.rows - 1);
  const double ax = fx - x0, ay = fy - y0;
  auto bilinear = [&](const cv::Mat& m) {
    return (1 - ay) * ((1 - ax) * m.at<float>(y0, x0) + ax * m.at<float>(y0, x1)) +
           ay * ((1 - ax) * m.at<float>(y1, x0) + ax * m.at<float>(y1, x1));
  };
  return {bilinear(field.fx), bilinear(field.fy)};
}

}  // namespace cmocap
