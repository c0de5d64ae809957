// The boundary search's chain of labels: the lower-envelope solution against the plain O(labels^2) Viterbi
// of the same two-pass procedure (two ways of computing the same thing), and known answers.
#include <gtest/gtest.h>

#include <limits>
#include <opencv2/core.hpp>

#include "cmocap/tracking/chain_labels.hpp"

namespace {

// The plain two-pass Viterbi: every pair of labels of neighbours tried, the first minimum kept.
std::vector<int> plain_chain_labels(const cv::Mat& unary, double smoothness) {
  const int n = unary.rows, k = unary.cols;
  const double inf = std::numeric_limits<double>::infinity();
  auto solve = [&](int first) {
    std::vector<double> cost(static_cast<size_t>(k)), next(static_cast<size_t>(k));
    std::vector<int> back(static_cast<size_t>(n * k));
    for (int a = 0; a < k; ++a) cost[a] = first < 0 || a == first ? unary.at<double>(0, a) : inf;
    for (int i = 1; i < n; ++i) {
      for (int b = 0; b < k; ++b) {
        double best = inf;
        int arg = 0;
        for (int a = 0; a < k; ++a)
          if (cost[a] + smoothness * (a - b) * (a - b) < best) best = cost[a] + smoothness * (a - b) * (a - b), arg = a;
        next[b] = best + unary.at<double>(i, b);
        back[static_cast<size_t>(i * k + b)] = arg;
      }
      cost.swap(next);
    }
    if (first >= 0)
      for (int a = 0; a < k; ++a) cost[a] += smoothness * (a - first) * (a - first);
    int a = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
    std::vector<int> labels(static_cast<size_t>(n));
    for (int i = n - 1; i >= 0; --i) {
      labels[static_cast<size_t>(i)] = a;
      if (i > 0) a = back[static_cast<size_t>(i * k + a)];
    }
    return labels;
  };
  return solve(solve(-1)[0]);
}

}  // namespace

TEST(ChainLabels, EqualsThePlainViterbiOnRandomCosts) {
  cv::RNG rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 40, k = 1 + (trial * 7) % 31;
    cv::Mat unary(n, k, CV_64F);
    rng.fill(unary, cv::RNG::UNIFORM, -5.0, 5.0);
    const double smoothness = trial % 5 == 0 ? 0.0 : rng.uniform(0.01, 3.0);
    EXPECT_EQ(cmocap::closed_chain_labels(unary, smoothness), plain_chain_labels(unary, smoothness))
        << "trial " << trial << ": " << n << " points, " << k << " labels, smoothness " << smoothness;
  }
}

TEST(ChainLabels, TiesGoToTheLowerLabelAsThePlainViterbi) {
  // Whole-number costs make exact ties common.
  cv::RNG rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    cv::Mat unary(12, 9, CV_64F);
    for (int i = 0; i < unary.rows; ++i)
      for (int a = 0; a < unary.cols; ++a) unary.at<double>(i, a) = rng.uniform(0, 3);
    EXPECT_EQ(cmocap::closed_chain_labels(unary, 1.0), plain_chain_labels(unary, 1.0)) << "trial " << trial;
  }
}

TEST(ChainLabels, KnownAnswers) {
  // Without smoothness each point takes its own cheapest label.
  cv::Mat unary(4, 5, CV_64F, cv::Scalar(1.0));
  const int cheapest[] = {0, 4, 2, 3};
  for (int i = 0; i < 4; ++i) unary.at<double>(i, cheapest[i]) = 0.0;
  EXPECT_EQ(cmocap::closed_chain_labels(unary, 0.0), (std::vector<int>{0, 4, 2, 3}));
  // Strong smoothness: one point's preference (cost 1 lower) does not pull it 4 labels (cost 10 * 16 * 2) away.
  cv::Mat flat(6, 5, CV_64F, cv::Scalar(0.0));
  flat.at<double>(3, 4) = -1.0;
  for (int i = 0; i < 6; ++i) flat.at<double>(i, 0) = -0.5;
  EXPECT_EQ(cmocap::closed_chain_labels(flat, 10.0), std::vector<int>(6, 0));
}
