#pragma once
// The matching problem of Eq. (17)/(18) from transported forms (private to the infer stage).
#include "homap/infer.h"

namespace homap::infer_detail {

/// Eq. (18): G = B_Bᵀ W B_B, C = G⁻¹ B_Bᵀ W Y, so ‖B_B M̄ − Y‖²_W = Σ_j (m_j − c_j)ᵀ G (m_j − c_j) + residual;
/// Eq. (17): G = I, C = the period matrix ∮_{b_i} Y_j. Throws NumericalError when G is not positive definite.
/// The constraint is M̄ Ω Mᵀ = Ω_B with Ω = oriented_form(Ω_A, orientation).
MatchingProblem matching_problem(const PreparedPair& prepared, const Surface& b, const Eigen::MatrixXd& Y,
                                 Objective objective, FormMetric metric, Orientation orientation,
                                 double* residual_constant = nullptr, Eigen::MatrixXd* period_matrix = nullptr);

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
