#pragma once
// Shi-Tomasi corners for motion prediction, picked from a frame's shared corner-strength map (a TiledMap):
// the selection cv::goodFeaturesToTrack makes (a quality level relative to the region's strongest corner,
// 3x3 local maxima, strongest first, a minimum distance) without recomputing the strength per contour.

#include <opencv2/core/mat.hpp>
#include <vector>

#include "cmocap/tracking/tiled_map.hpp"

namespace cmocap {

// The corner-strength map for TiledMap tiles: channel 0 the smaller eigenvalue of the gradients' covariance
// over a block of `block_size` px (cv::cornerMinEigenVal with a 3x3 Sobel), channel 1 how many columns on
// the tile's row the next 3x3 local maximum of it is (0: the pixel is one; to the row's end when none is);
// and its reach, px.
int corner_map_margin(int block_size);
void compute_corner_tile(const cv::Mat& padded, cv::Rect inner, int block_size, cv::Mat& out);

// Corners (image coordinates, whole pixels) of the box `roi` where `mask` (CV_8U, the box's size) is set, at
// most `max_corners`, none weaker than `quality` times the strongest corner in the mask, none closer than
// `min_distance` px to a stronger one. The box's outermost pixels are never picked (as in OpenCV).
std::vector<cv::Point2f> select_corners(const TiledMap& strength, cv::Rect roi, const cv::Mat& mask, int max_corners,
                                        double quality, double min_distance);

}  // namespace cmocap
