// Eq. (18)'s modulus-weighted target, fitted with an exact part (docs/robustness.md, "3. Modulus weights").
#include <Eigen/Cholesky>
#include <cmath>
#include <memory>
#include <vector>

#include "homap/operators.h"
#include "infer/problem.h"

namespace homap::infer_detail {
Eigen::MatrixXd closed_weighted_targets(const Surface& b, const Eigen::MatrixXd& BB, const Eigen::VectorXd& w,
                                        const Eigen::MatrixXcd& fields, const Eigen::MatrixXd& Y,
                                        const Eigen::MatrixXd& fallback) {
  Eigen::MatrixXd target = fallback;
  const SparseMatrix d = exterior_derivative0(b);  // (d g)_e = g(E(e,1)) − g(E(e,0))
  const SparseMatrix dt = d.transpose();
  std::unique_ptr<PositiveDefiniteSolver> solver;
  Eigen::MatrixXd BY(BB.rows(), BB.cols() + 1);
  BY.leftCols(BB.cols()) = BB;
  for (Index j = 0; j < Y.cols(); ++j) {
    Eigen::VectorXd wj(b.num_edges());
    for (Index e = 0; e < b.num_edges(); ++e)
      wj[e] = w[e] * std::abs(fields(b.E()(e, 0), j)) * std::abs(fields(b.E()(e, 1), j));
    // dᵀ (W_j + λ W) d with one vertex anchored (dg does not depend on g's constant).
    SparseMatrix L = dt * (wj + kExactPenalty * w).asDiagonal() * d;
    L.coeffRef(0, 0) += w.mean();
    if (solver)
      solver->refactorize(L);
    else
      solver = std::make_unique<PositiveDefiniteSolver>(L);
    BY.col(BB.cols()) = Y.col(j);
    const Eigen::MatrixXd WBY = wj.asDiagonal() * BY;
    const Eigen::MatrixXd X = solver->solve(dt * WBY);            // g for each of B's forms and for y
    const Eigen::MatrixXd R = WBY - wj.asDiagonal() * (d * X);    // W (I − d L⁻¹ dᵀ W) [B y]
    const Eigen::MatrixXd GR = BB.transpose() * R;                // [Bᵀ W P B, Bᵀ W P y]
    Eigen::MatrixXd G = GR.leftCols(BB.cols());
    G = 0.5 * (G + G.transpose()).eval();
    const Eigen::LLT<Eigen::MatrixXd> llt(G);
    if (llt.info() == Eigen::Success) target.col(j) = llt.solve(GR.col(BB.cols()));
  }
  return target;
}

}  // namespace homap::infer_detail
