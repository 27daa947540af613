#pragma once
// The weighted least-squares fits behind point-map transport (private to the maps stage).
#include <Eigen/Core>
#include <memory>

#include "homap/operators.h"

namespace homap::maps_detail {

/// min Σ_i c_i |(P_b z)_i − d_i|² + w zᴴ S z for any non-negative weights c and any w > 0, one column of d per
/// field. Every such system has the sparsity pattern of S (it contains the face-neighbour pattern of P_bᵀ P_b),
/// so all fits share one symbolic factorization; the numeric one is redone only when c or w change. Not safe for
/// concurrent use.
class WeightedFit {
 public:
  WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness);
  /// Unnormalized fields on B (|V_B| x d.cols()). The system must be positive definite (some c_i > 0).
  Eigen::MatrixXcd fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const;
  const SparseMatrix& evaluation() const { return P_b_; }

 private:
  SparseMatrix P_b_, P_bt_, S_;
  mutable std::unique_ptr<PositiveDefiniteSolver> solver_;
  mutable Eigen::VectorXd factored_c_;
  mutable double factored_w_ = 0;
};

}  // namespace homap::maps_detail
