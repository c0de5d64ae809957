#pragma once
// The labels (offsets along the normals) the boundary search gives a closed contour's points: the chain of
// labels with the least unary cost plus smoothness * (la - lb)^2 between neighbours (an open chain exactly,
// the closing pair as described below).

#include <opencv2/core/mat.hpp>
#include <vector>

namespace cmocap {

// `unary`: CV_64F, one row per point, one column per label (infinite entries are never chosen). The chain
// is solved open first, then again with the first label fixed to the open solution's so that the closing
// pair is scored too. Among labels of equal cost the lowest wins.
std::vector<int> closed_chain_labels(const cv::Mat& unary, double smoothness);

}  // namespace cmocap
