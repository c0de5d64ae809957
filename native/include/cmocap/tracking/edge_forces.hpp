#pragma once
// The snake's external force fields, computed with OpenCV on a region of a greyscale frame. Internal to the
// tracker (the user-facing feature images live in the images area).

#include <opencv2/core/mat.hpp>

namespace cmocap {

struct ForceField {
  cv::Mat fx, fy;        // CV_32F, px per iteration per unit weight
  cv::Point2d origin;    // image coordinates of the field's pixel (0, 0)
};

// Edge strength in [0, 1]: Gaussian-smoothed (sigma px) gradient magnitude divided by `contrast` (grey
// levels per px), clipped at 1. Input 8-bit greyscale, output CV_32F of the same size.
cv::Mat edge_strength(const cv::Mat& grey, double sigma, double contrast);

// The snake's edge map for TiledMap tiles: channel 0 the edge strength above, channels 1-2 its gradient
// (x, y) in 1/px, on the pixels `inner` of the grey cut `padded`. edge_map_margin is the filters' reach, px.
int edge_map_margin(double sigma);
void compute_edge_tile(const cv::Mat& padded, cv::Rect inner, double sigma, double contrast, cv::Mat& out);

// The gradient of `energy` (CV_32F) in units of 1/px.
ForceField gradient_field(const cv::Mat& energy, cv::Point2d origin);

// Gradient vector flow (Xu & Prince 1998) of the edge map: the gradient diffused into flat regions so
// that it reaches far from edges. mu is the smoothness weight (stable below 0.25), iterations the count.
ForceField gradient_vector_flow(const cv::Mat& energy, cv::Point2d origin, double mu, int iterations);

// Bilinear sample of the field at an image point; zero outside the field.
cv::Point2d sample(const ForceField& field, double x, double y);

}  // namespace cmocap
