#pragma once
// The whole method (Sec. 5): bases -> harmonic forms -> periodic potentials -> transport -> decoded forms on B
// -> exact symplectic matching -> homology map.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "homap/harmonic.h"
#include "homap/homology.h"
#include "homap/maps.h"
#include "homap/matching.h"
#include "homap/surface.h"

namespace homap {

/// Eq. (18) "alignment" (default): min ‖B_B M̄ − f(B_A)‖²_W. Eq. (17) "integral": min ‖M̄ − ∮_{b_i} f(a_j)‖².
enum class Objective { Alignment, Integral };
/// Inner product W of 1-forms on B's edges in Eq. (18): the plain sum over edges (as in the paper), or the
/// discrete L² product of 1-forms (cotan Hodge star).
enum class FormMetric { EdgeSum, Hodge };

Objective parse_objective(const std::string& name);      // "alignment" | "integral"; InputError otherwise
FormMetric parse_form_metric(const std::string& name);   // "edges" | "hodge"
std::string to_string(Objective objective);
std::string to_string(FormMetric metric);

struct InferOptions {
  TreeCotreeOptions basis_a, basis_b;                            ///< tree-cotree roots
  std::optional<std::vector<std::vector<Index>>> loops_a, loops_b;  ///< user bases (closed vertex sequences)
  Objective objective = Objective::Alignment;
  FormMetric metric = FormMetric::EdgeSum;
  MatchingOptions matching;
  /// Called after each stage with its name and duration in seconds (for progress output).
  std::function<void(const std::string&, double)> on_stage;
};

struct StageTimings {
  double load = 0, basis = 0, harmonic = 0, transport = 0, solve = 0, total = 0;
};

struct InferResult {
  int genus = 0;
  Objective objective = Objective::Alignment;
  FormMetric metric = FormMetric::EdgeSum;
  HomologyBasis basis_a, basis_b;
  HarmonicBasis harmonic_a, harmonic_b;
  Eigen::MatrixXcd potentials_a;      ///< periodic potentials z_j = exp(2πiφ_j) of A's forms (|V_A| x 2g)
  Eigen::MatrixXcd potentials_b;      ///< f(z_j): the potentials transported onto B (|V_B| x 2g)
  Eigen::MatrixXd transported_forms;  ///< f(B_A): |E_B| x 2g decoded images of A's harmonic forms
  Eigen::MatrixXd period_matrix;      ///< ∮_{b_i} f(a_j) (2g x 2g): Eq. (16) before rounding
  MatchingProblem problem;            ///< G and C (C = unconstrained real least-squares cohomology map)
  MatchingResult matching;            ///< cohomology map M̄, homology map M = M̄^{-T}, bounds, runner-up
  double residual_constant = 0;       ///< objective of Eq. (17)/(18) = matching.objective + residual_constant
  TransportStats map_stats;
  StageTimings timings;               ///< `load` is left for the caller to fill
};

/// Throws InputError when the genera differ (naming both) or a user basis is invalid.
InferResult infer_homology_map(const Surface& a, const Surface& b, const InputMap& map,
                               const InferOptions& options = {});

/// The result as the JSON text documented in docs/result-format.md.
std::string result_json(const InferResult& result, const Surface& a, const Surface& b);

}  // namespace homap
