#pragma once
// The matching problem of Eq. (17)/(18) from transported forms (private to the infer stage).
#include "homap/infer.h"

namespace homap::infer_detail {

/// Eq. (18): G = B_Bᵀ W B_B, C = G⁻¹ B_Bᵀ W Y, so ‖B_B M̄ − Y‖²_W = Σ_j (m_j − c_j)ᵀ G (m_j − c_j) + residual;
/// Eq. (17): G = I, C = the period matrix ∮_{b_i} Y_j. Throws NumericalError when G is not positive definite.
MatchingProblem matching_problem(const PreparedPair& prepared, const Surface& b, const Eigen::MatrixXd& Y,
                                 Objective objective, FormMetric metric, double* residual_constant = nullptr,
                                 Eigen::MatrixXd* period_matrix = nullptr);

}  // namespace homap::infer_detail
