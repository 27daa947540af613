#pragma once
// Internal entry point of the branch and bound (validated input, K = Ω_B⁻¹, T = Ω_A⁻¹).
#include <optional>

#include "homap/matching.h"
#include "matching/lattice.h"

namespace homap::matching_detail {

struct SolverOutput {
  MatrixXl best;
  double objective = 0, lower_bound = 0;
  bool optimal = false;
  bool cut_off = false;  // the lower bound reached MatchingOptions::cutoff first
  std::optional<MatrixXl> second;
  double second_objective = 0;
  bool runner_up_proven = false;
  double first_incumbent_objective = 0;
  double unit = 1;
  long long nodes = 0;
  double proof_seconds = 0;
};

SolverOutput solve_exact(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
                         const MatchingOptions& options);

}  // namespace homap::matching_detail
