#pragma once
// Maximum-weight derangement (assignment with a forbidden diagonal): the pair bound of the matching solver.
#include <Eigen/Core>
#include <vector>

namespace homap::matching_detail {

/// max over permutations σ with σ(j) ≠ j of Σ_j P(j, σ(j)), for a square P with r ≥ 2 finite entries
/// (the diagonal is ignored). Hungarian method, O(r³). Fills `sigma` with a maximizer when given.
/// For symmetric P, half of it bounds Σ_j f_j from below whenever f_j + f_k ≥ P(j, k) for all j ≠ k.
double max_derangement_weight(const Eigen::MatrixXd& P, std::vector<int>* sigma = nullptr);

}  // namespace homap::matching_detail
