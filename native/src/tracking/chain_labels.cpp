#include "cmocap/tracking/chain_labels.hpp"

#include <algorithm>
#include <limits>

namespace cmocap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// next[b] = u[b] + min over a of cost[a] + smoothness * (a - b)^2, and the lowest a that reaches it, for all
// b at once: the lower envelope of the parabolas cost[a] + smoothness * (b - a)^2 (Felzenszwalb and
// Huttenlocher's distance transform of sampled functions), O(labels) instead of O(labels^2).
class Envelope {
 public:
  explicit Envelope(int labels) : v_(static_cast<size_t>(labels)), z_(static_cast<size_t>(labels) + 1) {}

  void step(const std::vector<double>& cost, const double* u, double smoothness, std::vector<double>& next, int* back) {
    const int k_count = static_cast<int>(cost.size());
    if (!(smoothness > 0.0)) {
      const int a = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
      for (int b = 0; b < k_count; ++b) next[b] = cost[a] + u[b], back[b] = a;
      return;
    }
    int k = -1;
    for (int a = 0; a < k_count; ++a) {
      if (cost[a] == kInf) continue;
      const double fa = cost[a] + smoothness * a * a;
      double s = -kInf;
      // Parabola a passes below the last kept one from s on; kept ones it overtakes before they ever win go.
      while (k >= 0) {
        const int q = v_[static_cast<size_t>(k)];
        s = (fa - (cost[q] + smoothness * q * q)) / (2.0 * smoothness * (a - q));
        if (s > z_[static_cast<size_t>(k)]) break;
        --k;
        s = -kInf;
      }
      ++k;
      v_[static_cast<size_t>(k)] = a;
      z_[static_cast<size_t>(k)] = s;
      z_[static_cast<size_t>(k) + 1] = kInf;
    }
    if (k < 0) {  // no finite cost: nothing reaches any label
      for (int b = 0; b < k_count; ++b) next[b] = kInf, back[b] = 0;
      return;
    }
    k = 0;
    for (int b = 0; b < k_count; ++b) {
      // At an exact tie (b on a crossing) the lower label, kept first, wins.
      while (z_[static_cast<size_t>(k) + 1] < b) ++k;
      const int a = v_[static_cast<size_t>(k)];
      next[b] = cost[a] + smoothness * (b - a) * (b - a) + u[b];
      back[b] = a;
    }
  }

 private:
  std::vector<int> v_;     // labels of the parabolas on the envelope, left to right
  std::vector<double> z_;  // where each starts to be the lowest
};

}  // namespace

std::vector<int> closed_chain_labels(const cv::Mat& unary, double smoothness) {
  const int n = unary.rows, k_count = unary.cols;
  std::vector<int> back(static_cast<size_t>(n * k_count));
  std::vector<double> cost(static_cast<size_t>(k_count)), next(static_cast<size_t>(k_count));
  Envelope envelope(k_count);
  auto solve = [&](int first) {
    for (int a = 0; a < k_count; ++a) cost[a] = first < 0 || a == first ? unary.at<double>(0, a) : kInf;
    for (int i = 1; i < n; ++i) {
      envelope.step(cost, unary.ptr<double>(i), smoothness, next, &back[static_cast<size_t>(i * k_count)]);
      std::swap(cost, next);
    }
    if (first >= 0)
      for (int a = 0; a < k_count; ++a) cost[a] += smoothness * (a - first) * (a - first);
    int a = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
    std::vector<int> labels(static_cast<size_t>(n));
    for (int i = n - 1; i >= 0; --i) {
      labels[static_cast<size_t>(i)] = a;
      if (i > 0) a = back[static_cast<size_t>(i * k_count + a)];
    }
    return labels;
  };
  const std::vector<int> open = solve(-1);
  return solve(open[0]);
}

}  // namespace cmocap
