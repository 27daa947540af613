#include "maps/weighted_fit.h"

#include <algorithm>

#include "maps/transport.h"

namespace homap::maps_detail {
namespace {

// Complex columns as [real parts, imaginary parts] and back: the systems are real.
Eigen::MatrixXd fit_real_columns(const Eigen::MatrixXcd& z) {
  Eigen::MatrixXd parts(z.rows(), 2 * z.cols());
  parts << z.real(), z.imag();
  return parts;
}

Eigen::MatrixXcd fit_complex_columns(const Eigen::MatrixXd& x) {
  const Index k = Index(x.cols()) / 2;
  Eigen::MatrixXcd z(x.rows(), k);
  z.real() = x.leftCols(k);
  z.imag() = x.rightCols(k);
  return z;
}

// Position of entry (row, col) in a compressed matrix's value array, or -1.
Index fit_entry_position(const SparseMatrix& m, Index row, Index col) {
  const auto* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const auto* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  const auto* it = std::lower_bound(begin, end, row);
  return it != end && *it == row ? Index(it - m.innerIndexPtr()) : -1;
}

}  // namespace

WeightedFit::WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness, bool many_systems)
    : P_b_(std::move(P_b)), P_bt_(P_b_.transpose()), S_(std::move(unit_smoothness)), many_systems_(many_systems) {
  S_.makeCompressed();
  P_bt_.makeCompressed();
  for (Index i = 0; i < Index(P_bt_.cols()); ++i)
    for (auto p = P_bt_.outerIndexPtr()[i]; p < P_bt_.outerIndexPtr()[i + 1]; ++p)
      for (auto q = P_bt_.outerIndexPtr()[i]; q < P_bt_.outerIndexPtr()[i + 1]; ++q) {
        const Index at = fit_entry_position(S_, P_bt_.innerIndexPtr()[p], P_bt_.innerIndexPtr()[q]);
        if (at < 0) {
          scatter_.clear();
          return;
        }
        scatter_.push_back(at);
      }
}

void WeightedFit::factor(const Eigen::VectorXd& c, double w) const {
  if (solver_ && w == factored_w_ && c.size() == factored_c_.size() && c == factored_c_) return;
  SparseMatrix K;
  if (!scatter_.empty() || P_bt_.nonZeros() == 0) {
    K = w * S_;
    double* values = K.valuePtr();
    const double* b = P_bt_.valuePtr();
    size_t next = 0;
    for (Index i = 0; i < Index(P_bt_.cols()); ++i)
      for (auto p = P_bt_.outerIndexPtr()[i]; p < P_bt_.outerIndexPtr()[i + 1]; ++p)
        for (auto q = P_bt_.outerIndexPtr()[i]; q < P_bt_.outerIndexPtr()[i + 1]; ++q)
          values[scatter_[next++]] += c[i] * b[p] * b[q];
  } else {
    K = w * S_ + SparseMatrix(P_bt_ * c.asDiagonal() * P_b_);
  }
  if (solver_)
    solver_->refactorize(K);
  else
    solver_ = std::make_unique<PositiveDefiniteSolver>(
        K, many_systems_ ? PositiveDefiniteSolver::Reuse::Many : PositiveDefiniteSolver::Reuse::Once);
  factored_c_ = c;
  factored_w_ = w;
  ++counters_.factorizations;
}

Eigen::MatrixXd WeightedFit::apply(const Eigen::VectorXd& c, double w, const Eigen::MatrixXd& x) const {
  return w * (S_ * x) + P_bt_ * (c.asDiagonal() * (P_b_ * x));
}

Eigen::MatrixXcd WeightedFit::fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const {
  factor(c, w);
  return solve_complex(*solver_, P_bt_ * (c.asDiagonal() * d));
}

Eigen::MatrixXcd WeightedFit::refit(const Eigen::VectorXd& c, const Eigen::VectorXd& base, double w,
                                    const Eigen::MatrixXcd& d) const {
  if (c.size() != base.size()) return fit(c, w, d);
  const Index changed = Index((c.array() != base.array()).count());
  if (!refits_iteratively(changed, Index(d.cols()))) return fit(c, w, d);
  // Block conjugate gradients: one recurrence per real column, one preconditioner solve for all of them per
  // iteration. K(c) = K(base) − P_bᵀ diag(base − c) P_b, so the preconditioned matrix is the identity plus a
  // change of rank ≤ `changed`: at most changed + 1 iterations in exact arithmetic, twice that for rounding.
  const Eigen::MatrixXd b = fit_real_columns(P_bt_ * (c.asDiagonal() * d));
  Eigen::MatrixXd x = fit_real_columns(fit(base, w, d));
  Eigen::MatrixXd r = b - apply(c, w, x);
  const Eigen::ArrayXd limit = kRefitTolerance * b.colwise().norm().transpose().array();
  const auto converged = [&] { return (r.colwise().norm().transpose().array() <= limit).all(); };
  Eigen::MatrixXd z = solver_->solve(r), p = z;
  Eigen::ArrayXd rz = r.cwiseProduct(z).colwise().sum().transpose().array();
  for (int iteration = 0; !converged(); ++iteration) {
    if (iteration > 2 * (changed + 1) + 2) {
      ++counters_.fallbacks;
      return fit(c, w, d);
    }
    ++counters_.iterations;
    const Eigen::MatrixXd q = apply(c, w, p);
    for (Index j = 0; j < Index(x.cols()); ++j) {
      const double pq = p.col(j).dot(q.col(j));
      if (!(pq > 0)) continue;  // this column's residual is already 0
      const double alpha = rz[j] / pq;
      x.col(j) += alpha * p.col(j);
      r.col(j) -= alpha * q.col(j);
    }
    z = solver_->solve(r);
    const Eigen::ArrayXd rz_next = r.cwiseProduct(z).colwise().sum().transpose().array();
    for (Index j = 0; j < Index(x.cols()); ++j)
      p.col(j) = z.col(j) + (rz[j] > 0 ? rz_next[j] / rz[j] : 0.0) * p.col(j);
    rz = rz_next;
  }
  return fit_complex_columns(x);
}

}  // namespace homap::maps_detail
