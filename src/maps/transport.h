#pragma once
// Shared pieces of the transports (private to the maps stage).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "homap/maps.h"
#include "homap/operators.h"

namespace homap::maps_detail {

/// w · L M̃⁻¹ L on B, with M̃ the lumped mass of B scaled to unit total area.
SparseMatrix smoothness_term(const Surface& b, double weight);

/// Solves K x = rhs for complex rhs as real and imaginary parts in one block solve.
Eigen::MatrixXcd solve_complex(const PositiveDefiniteSolver& K, const Eigen::MatrixXcd& rhs);

/// Marks rows (vertices) with any entry below `eps` in modulus.
std::vector<char> near_zero_rows(const Eigen::MatrixXcd& z, double eps);

/// Scales every entry to unit modulus; entries below `eps` become 0. Returns the number of rows with such an
/// entry.
Index normalize_to_unit(Eigen::MatrixXcd& z, double eps);
/// Sets entries below `eps` in modulus to 0 and keeps the others. Returns the number of rows with such an entry.
Index zero_near_zero(Eigen::MatrixXcd& z, double eps);

/// Operator maps: keeps z (unit-modulus) where !bad and replaces the bad rows by the minimizer of
/// Σ_good |z(v) − z_v|² + w‖Δz‖², normalized. Sets stats.filled and stats.near_zero. Throws NumericalError
/// when every vertex is bad.
/// `smoothness` is smoothness_term(b, options.smoothness_weight).
void fill_harmonically(const SparseMatrix& smoothness, Eigen::MatrixXcd& z, const std::vector<char>& bad,
                       const TransportOptions& options, TransportStats& stats);

/// Per-correspondence weights from neighbourhood consensus (consensus.cpp): the posterior probability that a
/// correspondence is consistent with its neighbours (two-binomial mixture of shared k-nearest-neighbour counts,
/// fitted by EM), floored at kConsensusFloor. All 1 below kMinConsensusSamples correspondences.
struct ConsensusWeights {
  std::vector<double> weights;
  double inlier_share = 1;  ///< fitted share of consistent correspondences
};
constexpr int kConsensusNeighbours = 16;
constexpr Index kMinConsensusSamples = 4 * kConsensusNeighbours;
constexpr double kConsensusFloor = 1e-3;
ConsensusWeights consensus_weights(const Surface& a, const Surface& b, const Correspondences& pairs);

class WeightedFit;
/// The weight w of kSmoothnessGrid whose fits (with the fold's weights c set to 0) best predict the held-out
/// values d_i: 3 folds, score = c-weighted mean of Re(conj(ẑ_i / |ẑ_i|) d_i), the grid climbed from its middle
/// toward higher scores. data = d (one row per correspondence).
/// The weights of the cross-validation folds: `weights` with each fold's correspondences set to 0.
std::vector<Eigen::VectorXd> fold_weights(const Eigen::VectorXd& weights);

struct SmoothnessChoice {
  double weight = 1e-3;
  double score = 0;
  int evaluated = 0;  ///< grid weights scored
  std::vector<Eigen::MatrixXcd> fold_fits;  ///< the fits without each fold at the chosen weight (unnormalized)
};
SmoothnessChoice cross_validated_smoothness(const WeightedFit& fits, const Eigen::VectorXd& weights,
                                            const Eigen::MatrixXcd& data);

/// InputError unless the fields have one row per vertex of A.
void check_fields(Index vertices_of_a, const Eigen::MatrixXcd& fields_on_a, const std::string& kind);

}  // namespace homap::maps_detail
