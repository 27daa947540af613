#pragma once
// The matching problem of Eq. (17)/(18) from transported forms (private to the infer stage).
#include "homap/infer.h"

namespace homap::infer_detail {

/// Eq. (18): G = B_Bᵀ W B_B, C = G⁻¹ B_Bᵀ W Y, so ‖B_B M̄ − Y‖²_W = Σ_j (m_j − c_j)ᵀ G (m_j − c_j) + residual;
/// Eq. (17): G = I, C = the period matrix ∮_{b_i} Y_j. Throws NumericalError when G is not positive definite.
/// The constraint is M̄ Ω Mᵀ = Ω_B with Ω = oriented_form(Ω_A, orientation).
/// With `fields` (the transported fields Y was decoded from), C is closed_weighted_targets' (G and the residual
/// stay those of W).
MatchingProblem matching_problem(const PreparedPair& prepared, const Surface& b, const Eigen::MatrixXd& Y,
                                 Objective objective, FormMetric metric, Orientation orientation,
                                 double* residual_constant = nullptr, Eigen::MatrixXd* period_matrix = nullptr,
                                 const Eigen::MatrixXcd* fields = nullptr);

/// Eq. (18)'s target with modulus weights: column j minimizes, over c and a function g on B's vertices,
///   ‖B_B c + d g − y_j‖²_{W_j} + λ ‖d g‖²_W,   W_j = W scaled per edge pq by |z_j(p)| |z_j(q)|,  λ = kExactPenalty,
/// (closed_fit.cpp). The exact part d g takes up what the harmonic forms cannot concentrate, so a twist in a narrow
/// band of low modulus is not fitted away with its noise; where the modulus falls well below λ (the data cancelled
/// out) the penalty holds d g near 0 and the fit is the harmonic one of the rest of B. With unit moduli and the
/// Hodge metric (B_B co-closed in W) it is the plain fit. A column whose system is singular keeps `fallback`'s.
constexpr double kExactPenalty = 0.05;
Eigen::MatrixXd closed_weighted_targets(const Surface& b, const Eigen::MatrixXd& BB, const Eigen::VectorXd& w,
                                        const Eigen::MatrixXcd& fields, const Eigen::MatrixXd& Y,
                                        const Eigen::MatrixXd& fallback);

/// The solve under the orientation `mode` asks for; the other orientation is solved too (without runner-up or
/// progress reports) for the evidence. `problem` carries the preserving constraint (omega_a = Ω_A); the returned
/// problem carries the chosen one.
struct OrientedSolve {
  MatchingProblem problem;
  MatchingResult matching;
  OrientationEvidence evidence;
};
OrientedSolve solve_oriented(const MatchingProblem& problem, const MatchingOptions& options, OrientationMode mode);

/// The orientation's warnings (appended to `warnings`); true when they make the answer ambiguous.
bool orientation_warnings(const OrientationEvidence& evidence, std::vector<std::string>& warnings);

}  // namespace homap::infer_detail
