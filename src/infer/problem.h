#pragma once
// The matching problem of Eq. (17)/(18) from transported forms (private to the infer stage).
#include "homap/infer.h"

namespace homap::infer_detail {

/// Eq. (18): G = B_Bᵀ W B_B, C = G⁻¹ B_Bᵀ W Y, so ‖B_B M̄ − Y‖²_W = Σ_j (m_j − c_j)ᵀ G (m_j − c_j) + residual;
/// Eq. (17): G = I, C = the period matrix ∮_{b_i} Y_j. Throws NumericalError when G is not positive definite.
/// The constraint is M̄ Ω Mᵀ = Ω_B with Ω = oriented_form(Ω_A, orientation).
/// With `fields` (the transported fields Y was decoded from), Eq. (18)'s column j of C is the least-squares fit
/// in W scaled by |z_j(p)| |z_j(q)| on each edge pq (G and the residual stay those of W); a column whose weights
/// leave the system singular keeps the plain fit.
MatchingProblem matching_problem(const PreparedPair& prepared, const Surface& b, const Eigen::MatrixXd& Y,
                                 Objective objective, FormMetric metric, Orientation orientation,
                                 double* residual_constant = nullptr, Eigen::MatrixXd* period_matrix = nullptr,
                                 const Eigen::MatrixXcd* fields = nullptr);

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
