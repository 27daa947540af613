#pragma once
// Exact symplectic matching (Sec. 5.6): the integer cohomology map M̄ minimizing
//   Σ_j (m_j − c_j)ᵀ G (m_j − c_j)   subject to   M̄ Ω_A M̄ᵀ = Ω_B,
// solved to proven optimality by homap's own branch and bound (no external MIQCP solver).
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace homap {

using MatrixXi = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>;

struct MatchingProblem {
  Eigen::MatrixXd gram;    ///< G: n x n symmetric positive definite (n = 2g)
  Eigen::MatrixXd target;  ///< C: n x n real target; column j is the target of column m_j
  MatrixXi omega_a;        ///< Ω_A: antisymmetric, unimodular
  MatrixXi omega_b;        ///< Ω_B: antisymmetric, unimodular
};

struct MatchingOptions {
  /// Seconds; on expiry the best-so-far matrix and a certified bound return (status time_limit). Honoured
  /// by every phase: a feasible matrix from symplectic bases of Ω_A, Ω_B is always available, so even 0 works.
  double time_limit = 60.0;
  bool runner_up = true;         ///< also find the best feasible matrix different from the optimum
  double runner_up_gap = 4.0;    ///< search the runner-up only up to best + gap·s, s = det(G)^{1/n}
  /// Extra seconds (within time_limit) spent on proving the runner-up once the optimum is proven; the
  /// runner-up found so far is reported with runner_up_proven = false when this runs out.
  double runner_up_time_limit = 2.0;
  /// Stop as soon as the certified lower bound reaches this objective (status Cutoff): for callers that only need
  /// to know that no feasible matrix is below it (the other orientation's solve, docs/orientation.md). A matrix
  /// below it is still found and proven optimal as without a cutoff. Not NaN.
  double cutoff = std::numeric_limits<double>::infinity();
  /// Threads searching the root's subtrees (0: one per core). The search does not depend on it: answers and
  /// node counts are the same for every thread count (subtrees start from incumbents committed in order), so
  /// only the time differs. Heuristics pauses run on one more thread beside them when threads > 1.
  int threads = 0;
  static constexpr int kMaxThreads = 1024;  ///< larger counts are rejected
  /// Called about every 0.5 s during long solves (elapsed seconds, best objective, lower bound, nodes), one call at
  /// a time but possibly from another thread than the caller's; values never move the wrong way.
  std::function<void(double, double, double, long long)> progress;
};

/// Cutoff: the lower bound reached MatchingOptions::cutoff before the optimum was proven.
enum class MatchingStatus { Optimal, TimeLimit, Cutoff };
std::string to_string(MatchingStatus status);  // "optimal" | "time_limit" | "cutoff"

struct MatchingResult {
  MatrixXi cohomology_map;  ///< M̄ (verified: integer, M̄ Ω_A M̄ᵀ = Ω_B, det ±1)
  MatrixXi homology_map;    ///< M = M̄^{-T}, so that Mᵀ Ω_B M = Ω_A
  double objective = 0;     ///< exactly Σ_j (m_j − c_j)ᵀ G (m_j − c_j)
  double lower_bound = 0;   ///< certified: no feasible M̄ has a smaller objective
  MatchingStatus status = MatchingStatus::Optimal;
  long long nodes = 0;
  std::optional<MatrixXi> runner_up;      ///< best feasible M̄ ≠ optimum, if found within the gap
  std::optional<MatrixXi> runner_up_homology_map;  ///< its homology map M = M̄^{-T}
  std::vector<int> runner_up_differing_columns;    ///< columns j where the runner-up's M̄ differs from the answer's
  double runner_up_objective = 0;         ///< its objective, or the certified bound best + gap·s if none
  bool runner_up_proven = false;          ///< runner-up (or "none within the gap") proven, not just found
  /// Objective of the heuristic start: the dive + local search; if the dive ran out of time, also the
  /// symplectic-basis fallback polished by local search; if it ran out of effort (large genus, high noise),
  /// also the matrices found on the projected target (docs/solver.md).
  double first_incumbent_objective = 0;
  double unit = 1;                        ///< s = det(G)^{1/n}, the natural cost unit
  double proof_seconds = 0;               ///< when optimality was proven (status optimal), else = seconds
  /// Columns j whose target c_j is nearer (in the G-metric) to 0 than to any other integer vector: the input
  /// carries no information about class j (an undersampled handle), so column j of the answer is decided
  /// by the constraints and G alone and is ambiguous; see uninformative_columns().
  std::vector<int> uninformative_columns;
  double seconds = 0;
};

/// Throws InputError for shape mismatches, non-SPD G, non-finite C, or Ω that is not antisymmetric and
/// unimodular; never returns an unverified matrix. Deterministic for the same input.
MatchingResult solve_symplectic_matching(const MatchingProblem& problem, const MatchingOptions& options = {});

/// The columns j of `target` for which 0 is a nearest integer vector in the metric of `gram` (a tie with a
/// nonzero vector counts too). A unimodular matrix has no zero column, so for these the data proposes nothing.
std::vector<int> uninformative_columns(const Eigen::MatrixXd& gram, const Eigen::MatrixXd& target);

/// The columns j where x and y differ.
std::vector<int> differing_columns(const MatrixXi& x, const MatrixXi& y);

/// The objective Σ_j (m_j − c_j)ᵀ G (m_j − c_j) of any matrix.
double matching_objective(const MatchingProblem& problem, const MatrixXi& cohomology_map);
/// True iff M̄ Ω_A M̄ᵀ == Ω_B exactly.
bool is_symplectic(const MatrixXi& cohomology_map, const MatrixXi& omega_a, const MatrixXi& omega_b);

/// The canonical form J = [[0, I_g], [−I_g, 0]] (2g x 2g).
MatrixXi canonical_symplectic_form(int genus);

}  // namespace homap
