#pragma once
// Lower bounds at a node beyond the column bound (fixed cost + Σ each free column's cheapest listed point):
// the screen of a child before it is built, the pair bound (½ max derangement of the cheapest compatible
// pairs) and the root bound.
#include <Eigen/Core>
#include <vector>

#include "matching/candidates.h"
#include "matching/problem.h"

namespace homap::matching_detail {

/// Cheap bound for fixing column p := its e-th candidate: each other column's first compatible listed point at
/// or above its floor (`floors`, per free column; stored in lower[k] when given, for the pair screen). +inf
/// once the bound reaches thr.
double screen(const Problem& prob, const Node& node, int p, size_t e, double thr,
              std::vector<double>* lower = nullptr, const std::vector<double>* floors = nullptr);

struct PairBounds {
  Eigen::MatrixXd P;          // P(i, k) <= f_i + f_k for every feasible completion (free-column indices)
  double half = 0;            // ½ max derangement of P: bounds Σ_free f from below
  std::vector<double> other;  // other[i] bounds Σ_{k≠i} f_k from below (filled on demand by pair_others)
};

/// P(i, k) = min f_i(a) + f_k(b) over listed a, b with aᵀ K b = T_ik, capped by what an unlisted point
/// could reach (frontier of one list plus the other's first entry). Lists are first extended to
/// kPairList entries below each column's budget. False if some pair admits no point below thr (prune).
/// total is the node's column bound.
bool pair_bounds(Lists& lists, Node& node, double thr, double total, PairBounds& out);

/// Lower bound of Σ_{k≠i} f_k: the column bounds, or half the max derangement of P without column i
/// (computed once per column on demand: r of them cost O(r⁴)).
double pair_others(const Node& node, double total, PairBounds& pb, int i);

/// Pair screen for fixing free column p: ½ max derangement of W(k, l) = max(P(k, l), lower[k] + lower[l])
/// over k, l ≠ p (lower from screen()).
double pair_screen(const PairBounds& pb, int p, const std::vector<double>& lower);

/// max(column bound, pair bound) at the root, as a certified lower bound of the optimum given that the
/// incumbent costs thr (min with thr: the pair lists only cover points below thr).
double root_bound(Lists& lists, Node& root, double thr);

}  // namespace homap::matching_detail
