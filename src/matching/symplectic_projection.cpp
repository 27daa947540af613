// Gauss–Newton SQP onto {S : Sᵀ K S = T}. With Y = Kᵀ S the linearized constraint Sᵀ K D + Dᵀ K S = −F
// (F = Sᵀ K S − T) is W − Wᵀ = −F for W = Yᵀ D, so D = Y⁻ᵀ (X − F/2) with X symmetric and free; the
// X minimizing ‖S + D − C‖²_G solves P X + X P = Q with P = Aᵀ G A, A = Y⁻ᵀ.
#include "matching/symplectic_projection.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace homap::matching_detail {
double metric_distance(const Eigen::MatrixXd& G, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  const Eigen::MatrixXd D = X - Y;
  return (D.transpose() * G * D).trace();
}

std::optional<RealProjection> nearest_real_symplectic(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C,
                                                      const Eigen::MatrixXd& K, const Eigen::MatrixXd& T,
                                                      const Eigen::MatrixXd& start, double mu, int max_steps) {
  const Eigen::Index n = C.rows();
  constexpr double kFeasible = 1e-9;     // relative residual taken as on the group
  constexpr double kMaxPenalty = 1e4;    // the penalty may grow up to this factor
  const double mu0 = mu;
  auto residual = [&](const Eigen::MatrixXd& S) { return (S.transpose() * K * S - T).norm(); };
  auto merit = [&](const Eigen::MatrixXd& S) { return metric_distance(G, S, C) + mu * residual(S); };
  RealProjection out;
  out.S = start;
  double current = merit(out.S);
  if (!std::isfinite(current)) return std::nullopt;
  for (; out.steps < max_steps; ++out.steps) {
    const Eigen::MatrixXd& S = out.S;
    const Eigen::MatrixXd F = S.transpose() * K * S - T;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K.transpose() * S);
    if (!(std::abs(lu.determinant()) > 0) || lu.rcond() < 1e-12) return std::nullopt;
    const Eigen::MatrixXd A = lu.inverse().transpose();
    const Eigen::MatrixXd R0 = S - C - 0.5 * A * F;
    const Eigen::MatrixXd GA = G * A;
    const Eigen::MatrixXd P = A.transpose() * GA;
    Eigen::MatrixXd Q = -(GA.transpose() * R0);
    Q = (Q + Q.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (P + P.transpose()));
    if (eig.info() != Eigen::Success) return std::nullopt;
    const Eigen::MatrixXd& U = eig.eigenvectors();
    const Eigen::VectorXd& lambda = eig.eigenvalues();
    Eigen::MatrixXd X = U.transpose() * Q * U;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) X(i, j) /= lambda(i) + lambda(j);
    const Eigen::MatrixXd D = A * (U * X * U.transpose() - 0.5 * F);
    if (!D.allFinite()) return std::nullopt;
    double alpha = 1;
    Eigen::MatrixXd next = S + D;
    double value = merit(next);
    while (!(value < current) && alpha > 1e-4) {
      alpha *= 0.5;
      next = S + alpha * D;
      value = merit(next);
    }
    if (!(value < current)) {
      // No descent on the merit although S is off the group: the penalty is too weak for this step
      // (ill-conditioned Kᵀ C). A stronger one makes the step a descent direction again.
      if (residual(S) > kFeasible * (1 + T.norm()) && mu < kMaxPenalty * mu0) {
        mu *= 10;
        current = merit(S);
        continue;
      }
      break;  // no descent left: converged as far as doubles tell
    }
    const double step = alpha * D.norm();
    out.S = std::move(next);
    current = value;
    if (step <= 1e-10 * (1 + out.S.norm())) {
      ++out.steps;
      break;
    }
  }
  out.distance = metric_distance(G, out.S, C);
  out.residual = residual(out.S);
  return out;
}

}  // namespace homap::matching_detail
