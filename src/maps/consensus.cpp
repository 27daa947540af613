// Neighbourhood consensus of point correspondences: a correspondence whose A-neighbours map near its own image
// is consistent with a continuous map; a permuted (outlier) image has no such neighbours. nanoflann stays here.
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "maps/transport.h"

namespace homap::maps_detail {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Points, 3, nanoflann::metric_L2_Simple>;

// The k nearest other points of every point (sorted indices, self excluded), k·n entries.
std::vector<Index> nearest_neighbours(const Points& p, int k) {
  const Index n = Index(p.rows());
  const Tree tree(3, std::cref(p), 16);
  std::vector<Index> out(size_t(n) * size_t(k));
  std::vector<Eigen::Index> idx(size_t(k) + 1);
  std::vector<double> dist(size_t(k) + 1);
  for (Index i = 0; i < n; ++i) {
    const double q[3] = {p(i, 0), p(i, 1), p(i, 2)};
    tree.query(q, size_t(k) + 1, idx.data(), dist.data());
    Index* row = out.data() + size_t(i) * size_t(k);
    int filled = 0;
    for (int r = 0; r <= k && filled < k; ++r)
      if (Index(idx[size_t(r)]) != i) row[filled++] = Index(idx[size_t(r)]);
    while (filled < k) row[filled++] = Index(idx[size_t(k)]);  // duplicates of i's position: keep k entries
    std::sort(row, row + k);
  }
  return out;
}

// log P(c | Binomial(k, p)) for c = 0..k.
std::vector<double> log_binomial(int k, double p) {
  std::vector<double> out(static_cast<size_t>(k) + 1);
  for (int c = 0; c <= k; ++c)
    out[size_t(c)] = std::lgamma(k + 1.0) - std::lgamma(c + 1.0) - std::lgamma(k - c + 1.0) + c * std::log(p) +
                     (k - c) * std::log1p(-p);
  return out;
}

}  // namespace

ConsensusWeights consensus_weights(const Surface& a, const Surface& b, const Correspondences& pairs) {
  const Index n = Index(pairs.on_a.size());
  ConsensusWeights result;
  result.weights.assign(size_t(n), 1.0);
  if (n < kMinConsensusSamples) return result;
  const int k = kConsensusNeighbours;
  Points pa(n, 3), pb(n, 3);
  for (Index i = 0; i < n; ++i) {
    pa.row(i) = point_position(a, pairs.on_a[size_t(i)]).transpose();
    pb.row(i) = point_position(b, pairs.on_b[size_t(i)]).transpose();
  }
  const std::vector<Index> na = nearest_neighbours(pa, k), nb = nearest_neighbours(pb, k);
  std::vector<int> shared(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const Index* x = na.data() + size_t(i) * size_t(k);
    const Index* y = nb.data() + size_t(i) * size_t(k);
    int c = 0;
    for (int s = 0, t = 0; s < k && t < k;) {
      if (x[s] == y[t]) ++c, ++s, ++t;
      else if (x[s] < y[t]) ++s;
      else ++t;
    }
    shared[size_t(i)] = c;
  }
  // Two-binomial mixture of the shared-neighbour counts: a random image shares each of its k neighbours with
  // probability k / (n − 1); a consistent one with a probability p1 fitted by EM, as is the inlier share π.
  const double p0 = double(k) / double(n - 1);
  double mean = 0;
  for (int c : shared) mean += c;
  mean /= double(n) * k;
  double pi = 0.5, p1 = std::clamp(std::max(mean, 2 * p0), 2 * p0, 1 - 1e-9);
  std::vector<double> r(static_cast<size_t>(n));
  const std::vector<double> log_p0 = log_binomial(k, p0);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const std::vector<double> log_p1 = log_binomial(k, p1);
    std::vector<double> posterior(size_t(k) + 1);
    for (int c = 0; c <= k; ++c)
      posterior[size_t(c)] = 1 / (1 + std::exp(std::log1p(-pi) + log_p0[size_t(c)] - std::log(pi) - log_p1[size_t(c)]));
    double sum_r = 0, sum_rc = 0;
    for (Index i = 0; i < n; ++i) {
      const int c = shared[size_t(i)];
      r[size_t(i)] = posterior[size_t(c)];
      sum_r += r[size_t(i)];
      sum_rc += r[size_t(i)] * c;
    }
    const double pi_new = std::clamp(sum_r / n, 1e-3, 1 - 1e-3);
    const double p1_new = std::clamp(sum_rc / std::max(sum_r * k, 1e-12), 1.01 * p0, 1 - 1e-9);
    const bool done = std::abs(pi_new - pi) < 1e-6 && std::abs(p1_new - p1) < 1e-6;
    pi = pi_new;
    p1 = p1_new;
    if (done) break;
  }
  result.inlier_share = pi;
  for (Index i = 0; i < n; ++i) result.weights[size_t(i)] = std::max(r[size_t(i)], kConsensusFloor);
  return result;
}

}  // namespace homap::maps_detail
