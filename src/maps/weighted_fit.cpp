#include "maps/weighted_fit.h"

#include "maps/transport.h"

namespace homap::maps_detail {

WeightedFit::WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness)
    : P_b_(std::move(P_b)), P_bt_(P_b_.transpose()), S_(std::move(unit_smoothness)) {}

Eigen::MatrixXcd WeightedFit::fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const {
  if (!solver_ || w != factored_w_ || c.size() != factored_c_.size() || c != factored_c_) {
    const SparseMatrix K = w * S_ + SparseMatrix(P_bt_ * c.asDiagonal() * P_b_);
    if (solver_)
      solver_->refactorize(K);
    else
      solver_ = std::make_unique<PositiveDefiniteSolver>(K);
    factored_c_ = c;
    factored_w_ = w;
  }
  return solve_complex(*solver_, P_bt_ * (c.asDiagonal() * d));
}

}  // namespace homap::maps_detail
