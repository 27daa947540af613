// Automatic smoothness for point maps: k-fold cross-validation over kSmoothnessGrid.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "maps/transport.h"
#include "maps/weighted_fit.h"

namespace homap::maps_detail {
namespace {

constexpr int kFolds = 3;
constexpr double kIteratedTie = 1e-8;

// Fold of correspondence i: a fixed pseudo-random assignment (SplitMix64 of the index), so the choice is
// reproducible and does not depend on the order in which a file lists nearby samples.
int fold_of(Index i) {
  std::uint64_t z = std::uint64_t(i) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return int((z ^ (z >> 31)) % kFolds);
}

}  // namespace

std::vector<Eigen::VectorXd> fold_weights(const Eigen::VectorXd& weights) {
  std::vector<Eigen::VectorXd> train(kFolds, weights);
  for (Index i = 0; i < Index(weights.size()); ++i) train[size_t(fold_of(i))][i] = 0;
  return train;
}

SmoothnessChoice cross_validated_smoothness(const WeightedFit& fits, const Eigen::VectorXd& weights,
                                            const Eigen::MatrixXcd& data) {
  const SparseMatrix& P_b = fits.evaluation();
  const Index n = Index(P_b.rows());
  constexpr int kGrid = int(std::size(kSmoothnessGrid));
  SmoothnessChoice choice;
  if (n < kFolds) return choice;
  const std::vector<Eigen::VectorXd> train = fold_weights(weights);
  const bool iterated = fits.iterative(Index(data.cols()));
  // Per correspondence: the mean cosine between its held-out prediction and its value (1 = perfect).
  std::vector<Eigen::VectorXd> agreement(kGrid);
  std::vector<std::vector<Eigen::MatrixXcd>> fold_fits(kGrid);
  const double total = weights.sum();
  const auto evaluate = [&](int g) {
    if (agreement[size_t(g)].size()) return;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    for (int f = 0; f < kFolds; ++f) {
      Eigen::MatrixXcd fold_fit = fits.refit(train[size_t(f)], weights, kSmoothnessGrid[g], data);
      const Eigen::MatrixXcd predicted = P_b * fold_fit;
      // Large dense fits keep their last solution per fold themselves (WeightedFit::iterative()): only the
      // chosen weight's are asked for again, instead of holding every grid point's.
      if (!iterated) fold_fits[size_t(g)].push_back(std::move(fold_fit));
      for (Index i = 0; i < n; ++i) {
        if (fold_of(i) != f) continue;
        for (Index j = 0; j < Index(data.cols()); ++j) {
          const double r = std::abs(predicted(i, j));
          if (r > 0) a[i] += std::real(std::conj(predicted(i, j)) * data(i, j)) / r;
        }
        a[i] /= std::max<double>(1, double(data.cols()));
      }
    }
    agreement[size_t(g)] = std::move(a);
  };
  const auto score_of = [&](int g) {
    evaluate(g);
    return weights.dot(agreement[size_t(g)]) / std::max(total, 1e-300);
  };
  // Weighted mean and standard error of the paired per-correspondence gain of grid point g over h.
  const auto gain_and_error = [&](int g, int h) {
    evaluate(g);
    evaluate(h);
    const Eigen::VectorXd d = agreement[size_t(g)] - agreement[size_t(h)];
    const double mean = weights.dot(d) / std::max(total, 1e-300);
    const double var = (weights.array().square() * (d.array() - mean).square()).sum() / std::max(total * total, 1e-300);
    return std::pair{mean, std::sqrt(var)};
  };
  // The held-out score is unimodal in log w in practice: start in the middle of the grid and climb. Large dense
  // fits (WeightedFit::iterative()) start at the least smoothing instead, where their iterations are fewest
  // (the systems' condition grows with w) and where such maps' choice usually is.
  int best = iterated ? 0 : kGrid / 2;
  // Iterated fits are exact to about their tolerance, so score differences below kIteratedTie are ties there (a
  // clean map's scores differ by 1e-12 between neighbouring w; the factorized fits break such ties reproducibly).
  const double tie = iterated ? kIteratedTie : 0.0;
  for (int step : {-1, +1})
    while (best + step >= 0 && best + step < kGrid && score_of(best + step) > score_of(best) + tie) best += step;
  // Then the least smoothing the held-out data cannot reject (one standard error of the paired gain): with few
  // or clean correspondences the scores are flat, and interpolating keeps the windings that smoothing can wash
  // out; with noisy ones the gain of smoothing is many standard errors and stays.
  while (best > 0) {
    const auto [gain, error] = gain_and_error(best, best - 1);
    if (gain > std::max(error, tie)) break;
    --best;
  }
  choice.weight = kSmoothnessGrid[best];
  choice.score = score_of(best);
  choice.fold_fits = std::move(fold_fits[size_t(best)]);
  if (iterated)
    for (int f = 0; f < kFolds; ++f)
      choice.fold_fits.push_back(fits.refit(train[size_t(f)], weights, choice.weight, data));
  for (const Eigen::VectorXd& a : agreement) choice.evaluated += a.size() > 0;
  return choice;
}

}  // namespace homap::maps_detail
