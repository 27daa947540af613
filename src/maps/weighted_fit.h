#pragma once
// The weighted least-squares fits behind point-map transport (private to the maps stage).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "homap/operators.h"

namespace homap::maps_detail {

/// Work done by a WeightedFit (for tests and benchmarks).
struct FitCounters {
  int factorizations = 0;  ///< numeric factorizations (the first one includes the symbolic analysis)
  int iterations = 0;      ///< conjugate-gradient iterations of refit(), in all
  int fallbacks = 0;       ///< refits whose iterations did not converge and that were factorized instead
};

/// min Σ_i c_i |(P_b z)_i − d_i|² + w zᴴ S z for any non-negative weights c and any w > 0, one column of d per
/// field. Every such system has the sparsity pattern of S (it contains the face-neighbour pattern of P_bᵀ P_b),
/// so all fits share one symbolic factorization; the numeric one is redone only when c or w change. Not safe for
/// concurrent use.
class WeightedFit {
 public:
  WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness);
  /// Unnormalized fields on B (|V_B| x d.cols()). The system must be positive definite (some c_i > 0).
  Eigen::MatrixXcd fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const;
  /// The same fit, for weights c that differ from `base` (also positive definite) in few samples (a
  /// cross-validation fold of a sparse map): with at most kMaxRefitChanges changed samples the system of c is a
  /// low-rank change of that of base, and conjugate gradients preconditioned by base's factorization at w,
  /// started from base's fit, converge in about as many iterations as samples changed, each much cheaper than a
  /// factorization. Converged to a relative residual of kRefitTolerance per column, else (and with more changed
  /// samples) factorized like fit().
  Eigen::MatrixXcd refit(const Eigen::VectorXd& c, const Eigen::VectorXd& base, double w,
                         const Eigen::MatrixXcd& d) const;
  const SparseMatrix& evaluation() const { return P_b_; }
  const FitCounters& counters() const { return counters_; }

  static constexpr int kMaxRefitChanges = 12;
  static constexpr double kRefitTolerance = 1e-12;

 private:
  void factor(const Eigen::VectorXd& c, double w) const;
  // (w S + P_bᵀ diag(c) P_b) x for real columns x, without assembling the matrix.
  Eigen::MatrixXd apply(const Eigen::VectorXd& c, double w, const Eigen::MatrixXd& x) const;

  SparseMatrix P_b_, P_bt_, S_;
  // For each sample, the positions in S_'s value array of the 3 x 3 entries P_bᵀ diag(c) P_b adds to (row-major
  // over the sample's nonzeros), so a system is assembled by a scatter into w S's values; empty when some entry
  // is outside S's pattern (then the sparse product is used).
  std::vector<Index> scatter_;
  mutable std::unique_ptr<PositiveDefiniteSolver> solver_;
  mutable Eigen::VectorXd factored_c_;
  mutable double factored_w_ = 0;
  mutable FitCounters counters_;
};

}  // namespace homap::maps_detail
