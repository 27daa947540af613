#pragma once
// Symplectic transvections M ← M(I + k v vᵀ T) and M ← (I + k u uᵀ K)M: they keep Mᵀ K M = T, so they are
// the moves of the local search that polishes every new incumbent, and of the runner-up seed.
#include <optional>
#include <vector>

#include "matching/budget.h"
#include "matching/lattice.h"
#include "matching/problem.h"

namespace homap::matching_detail {

/// Unit vectors, then the rows of a symplectic basis of `form` that are not unit vectors (for forms far from J
/// the unit vectors alone miss the moves that matter).
std::vector<VectorXl> transvection_directions(const MatrixXl& form);

/// A feasible matrix from symplectic bases of both forms, before any search. Nullopt if the bases outgrow the
/// exact entry range (only for forms with large entries; the dive remains).
std::optional<MatrixXl> symplectic_fallback(const Problem& prob);

/// Greedy descent by transvections, each with its optimal integer k; stops after max_rounds moves or once
/// `deadline` seconds (budget's clock) have elapsed, by default the time limit plus kGrace. True if M moved.
bool local_search(const Problem& prob, const Budget& budget, MatrixXl& M, int max_rounds = 200,
                  double deadline = kInf);

/// The cheapest transvection neighbour of M (k ≠ 0): a good runner-up candidate.
std::optional<MatrixXl> best_neighbor(const Problem& prob, const MatrixXl& M);

}  // namespace homap::matching_detail
