#include "cmocap/tracking/assign.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace cmocap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Viterbi over candidate boundary samples: point i may take sample base[i] + a, a in [0, width).
// With `first_fixed` >= 0 the first point must take that candidate and the closing pair (last, first) is
// scored too.
struct Chain {
  const Points& predicted;
  const Points& boundary;  // m samples, cyclic
  std::vector<long> base;
  int width;
  double lambda;
  double evenness;  // 0: keep the predicted distances, 1: even spacing along the boundary
  double even_gap;  // boundary length / number of points, px

  glm::dvec2 at(long j) const {
    const long m = static_cast<long>(boundary.size());
    return boundary[static_cast<size_t>(((j % m) + m) % m)];
  }
  double unary(size_t i, long j) const {
    const glm::dvec2 d = predicted[i] - at(j);
    return glm::dot(d, d);
  }
  // Chords between boundary samples j - delta and j, for the deltas that neighbouring candidates can have:
  // the chain evaluates width^2 pairs per point, but along the cyclic boundary they are only m * (deltas)
  // distinct chords, each computed once here.
  long delta_min = 1, delta_max = 0;
  std::vector<double> chords;  // [(j mod m) * (delta_max - delta_min + 1) + delta - delta_min]

  void measure_chords() {
    const long n = static_cast<long>(base.size()), m = static_cast<long>(boundary.size());
    long lo = base[0] + m - base[static_cast<size_t>(n - 1)], hi = lo;  // the closing pair's step
    for (long i = 1; i < n; ++i) {
      const long step = base[static_cast<size_t>(i)] - base[static_cast<size_t>(i - 1)];
      lo = std::min(lo, step), hi = std::max(hi, step);
    }
    delta_min = std::max(1L, lo - (width - 1));
    delta_max = hi + (width - 1);
    const long span = delta_max - delta_min + 1;
    chords.assign(static_cast<size_t>(m * std::max(0L, span)), 0.0);
    for (long j = 0; j < m; ++j) {
      // Sample j - d wrapped into [0, m), stepped back one per delta (no division per chord).
      long from = ((j - delta_min) % m + m) % m;
      double* row = &chords[static_cast<size_t>(j * span)];
      for (long d = 0; d < span; ++d) {
        row[d] = glm::distance(boundary[static_cast<size_t>(from)], boundary[static_cast<size_t>(j)]);
        from = from == 0 ? m - 1 : from - 1;
      }
    }
  }

  // The measured chord ending at sample j over `delta` samples (delta_min <= delta <= delta_max); the ones
  // for delta - 1, delta - 2, ... lie just before it.
  const double* chord(long j, long delta) const {
    const long m = static_cast<long>(boundary.size());
    return &chords[static_cast<size_t>((((j % m) + m) % m) * (delta_max - delta_min + 1) + delta - delta_min)];
  }

  // Neighbours keep their predicted distance (chord, not arc: skipping a spurious detour of the boundary is free).
  double pair(long j_prev, long j, double expected) const {
    const long delta = j - j_prev;
    if (delta < 1) return kInf;
    const double chord_length = delta > delta_max ? glm::distance(at(j_prev), at(j)) : *chord(j, delta);
    const double dev = chord_length - expected;
    return lambda * dev * dev;
  }

  std::vector<long> solve(int first_fixed, double& total) const {
    const size_t n = predicted.size();
    const size_t w = static_cast<size_t>(width);
    const long m = static_cast<long>(boundary.size());
    // Each point's candidate samples, looked up once (the inner loop below runs width^2 times per point).
    std::vector<glm::dvec2> candidate(n * w);
    for (size_t i = 0; i < n; ++i)
      for (size_t a = 0; a < w; ++a) candidate[i * w + a] = at(base[i] + static_cast<long>(a));
    std::vector<double> cost(w, kInf), next(w), total_cost(w);
    std::vector<int> from(n * w, 0);
    for (int a = 0; a < width; ++a)
      if (first_fixed < 0 || a == first_fixed) cost[a] = unary(0, base[0] + a);
    for (size_t i = 1; i < n; ++i) {
      const double expected = (1.0 - evenness) * glm::distance(predicted[i], predicted[i - 1]) + evenness * even_gap;
      const glm::dvec2* here = &candidate[i * w];
      const long step = base[i] - base[i - 1];  // j - j_prev = step + a - p must be at least 1
      for (int a = 0; a < width; ++a) {
        double best = kInf;
        int arg = 0;
        // Only p with delta = step + a - p >= 1; unreachable candidates cost infinity and never win. The sums
        // first (they vectorise), then the minimum. None is reachable when two points share a place along the
        // contour (step 0): then no chord is looked up either (it would lie before the table).
        const int p_end = static_cast<int>(std::min<long>(width, step + a));
        const double* chords_to_a = p_end > 0 ? chord(base[i] + a, step + a) : nullptr;
        for (int p = 0; p < p_end; ++p) {
          const double dev = chords_to_a[-p] - expected;
          total_cost[p] = cost[p] + lambda * dev * dev;
        }
        // The first minimum, as a running "c < best" would keep.
        for (int p = 0; p < p_end; ++p)
          if (total_cost[p] < best) best = total_cost[p], arg = p;
        next[a] = best + glm::dot(predicted[i] - here[a], predicted[i] - here[a]);
        from[i * w + static_cast<size_t>(a)] = arg;
      }
      std::swap(cost, next);
    }
    if (first_fixed >= 0) {
      const double expected = (1.0 - evenness) * glm::distance(predicted.back(), predicted.front()) + evenness * even_gap;
      for (int a = 0; a < width; ++a) cost[a] += pair(base[n - 1] + a, base[0] + first_fixed + m, expected);
    }
    int a = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
    total = cost[a];
    std::vector<long> j(n);
    for (size_t i = n; i-- > 0;) {
      j[i] = base[i] + a;
      if (i > 0) a = from[i * w + static_cast<size_t>(a)];
    }
    return j;
  }
};

// Above this many point-sample pairs the rotations are tried in a subsample's order (about 1 000 points).
constexpr double kOrderedRotations = 4.0e6;
// Points in the subsample that orders them.
constexpr int kRankingPoints = 64;

}  // namespace

long best_rotation(const Points& predicted, const Points& samples, const std::vector<long>& offsets) {
  const long m = static_cast<long>(samples.size());
  const size_t n = predicted.size();
  // The sum for rotation k over the points i = 0, step, 2 step, ..., stopped once `going_on` says no.
  const auto sum = [&](long k, size_t step, const auto& going_on) {
    double cost = 0.0;
    for (size_t i = 0; i < n && going_on(cost); i += step) {
      const long j = k + offsets[i];  // in [0, 2m): one subtraction, not a modulo, wraps it
      const glm::dvec2 d = predicted[i] - samples[static_cast<size_t>(j >= m ? j - m : j)];
      cost += glm::dot(d, d);
    }
    return cost;
  };
  // A k wins with a lower sum, or an equal one and a lower k: so the visiting order does not change which.
  long shift = 0;
  double best = kInf;
  const auto visit = [&](long k) {
    const auto better = [&](double cost) { return cost < best || (cost == best && k < shift); };
    const double cost = sum(k, 1, better);
    if (better(cost)) best = cost, shift = k;
  };
  if (static_cast<double>(n) * static_cast<double>(m) <= kOrderedRotations) {
    for (long k = 0; k < m; ++k) visit(k);
    return shift;
  }
  const size_t step = std::max<size_t>(1, n / kRankingPoints);
  std::vector<double> rough(static_cast<size_t>(m));
  std::vector<long> order(static_cast<size_t>(m));
  for (long k = 0; k < m; ++k) {
    rough[static_cast<size_t>(k)] = sum(k, step, [](double) { return true; });
    order[static_cast<size_t>(k)] = k;
  }
  std::stable_sort(order.begin(), order.end(), [&](long a, long c) { return rough[static_cast<size_t>(a)] < rough[static_cast<size_t>(c)]; });
  for (const long k : order) visit(k);
  return shift;
}

Points assign_in_order(const Points& predicted, const Points& boundary, double spacing_weight, double even_spacing,
                       int max_window) {
  const int n = static_cast<int>(predicted.size());
  const int m = 4 * n;  // boundary samples per point: the resolution of the assignment
  Points b = boundary;
  if ((signed_area(b) > 0.0) != (signed_area(predicted) > 0.0)) std::reverse(b.begin(), b.end());
  b = resample_by_arc_length(b, true, m);

  // Each point's place along the predicted contour as a fraction of its perimeter, in boundary samples.
  const std::vector<double> s = cumulative_arc_length(predicted, true);
  const double perimeter = std::max(s.back(), 1e-9);
  std::vector<long> ref(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) ref[i] = std::lround(s[i] / perimeter * m);

  // The rotation of that reference spacing that fits best centres each point's search window.
  Chain chain{predicted, b, std::vector<long>(static_cast<size_t>(n)), 0, spacing_weight, std::clamp(even_spacing, 0.0, 1.0),
              arc_length(b, true) / n, 1, 0, {}};
  const long shift = best_rotation(predicted, b, ref);
  const int w = std::clamp(m / 8, 4, std::max(4, max_window));
  chain.width = 2 * w + 1;
  for (int i = 0; i < n; ++i) chain.base[i] = shift + ref[i] - w;

  chain.measure_chords();
  // Open chain first; then again with its first point fixed so that the closing pair is scored as well.
  double total = 0.0;
  std::vector<long> j = chain.solve(-1, total);
  const std::vector<long> closed = chain.solve(static_cast<int>(j[0] - chain.base[0]), total);
  if (total < kInf) j = closed;
  Points out(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<size_t>(i)] = chain.at(j[i]);
  return out;
}

}  // namespace cmocap
