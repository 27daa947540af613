// Automatic smoothness for point maps: k-fold cross-validation over kSmoothnessGrid.
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <vector>

#include "maps/transport.h"
#include "maps/weighted_fit.h"

namespace homap::maps_detail {
namespace {

constexpr int kFolds = 3;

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
  std::vector<double> scores(kGrid, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::vector<Eigen::MatrixXcd>> fold_fits(kGrid);
  const auto score_of = [&](int g) {
    if (!std::isnan(scores[size_t(g)])) return scores[size_t(g)];
    double score = 0, total = 0;
    for (int f = 0; f < kFolds; ++f) {
      fold_fits[size_t(g)].push_back(fits.fit(train[size_t(f)], kSmoothnessGrid[g], data));
      const Eigen::MatrixXcd predicted = P_b * fold_fits[size_t(g)].back();
      for (Index i = 0; i < n; ++i) {
        if (fold_of(i) != f) continue;
        for (Index j = 0; j < Index(data.cols()); ++j) {
          const double r = std::abs(predicted(i, j));
          if (r > 0) score += weights[i] * std::real(std::conj(predicted(i, j)) * data(i, j)) / r;
        }
        total += weights[i] * double(data.cols());
      }
    }
    return scores[size_t(g)] = score / std::max(total, 1e-300);
  };
  // The held-out score is unimodal in log w in practice: start in the middle of the grid and climb.
  int best = kGrid / 2;
  for (int step : {-1, +1})
    while (best + step >= 0 && best + step < kGrid && score_of(best + step) > score_of(best)) best += step;
  choice.weight = kSmoothnessGrid[best];
  choice.score = score_of(best);
  choice.fold_fits = std::move(fold_fits[size_t(best)]);
  for (double s : scores) choice.evaluated += !std::isnan(s);
  return choice;
}

}  // namespace homap::maps_detail
