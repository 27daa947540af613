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

/// How well the input map supports a column of the answer (docs/confidence.md), from strong to weak:
/// Determined: every resampled inference agrees and the transported class lies near the answer's column;
/// Completed: the resampled inferences agree, but the transported class is far from the answer's column (or 0):
///   the map pins it down only weakly and the symplectic constraint chose the simplest compatible class;
/// Ambiguous: resampled inferences disagree on it.
enum class Support { Determined, Completed, Ambiguous };
std::string to_string(Support s);  // "determined" | "completed" | "ambiguous"

struct ColumnConfidence {
  double agreement = 1;  ///< share of the resampled inferences whose column j equals the answer's (1 without them)
  double fit = 0;        ///< ‖c_j − m̄_j‖_G / ‖m̄_j‖_G: distance of the transported class from the answer's column
  Support support = Support::Determined;
};
struct AnswerConfidence {
  Support support = Support::Determined;  ///< the weakest column's
  int resamples = 0;   ///< resampled inferences run (0 for operator maps or when switched off)
  /// Mean over resamples and columns of (c_j^resampled − c_j)ᵀ G (c_j^resampled − c_j) / 2g: the noise σ² of
  /// the target per coordinate, in the G-metric.
  double target_spread = 0;
  /// (runner-up objective − optimum) / (2 target_spread): the log-likelihood ratio of the answer over the
  /// runner-up if the target's errors were Gaussian with that spread (0 without resamples). Informative only:
  /// a biased target can make it large for a wrong answer.
  double evidence = 0;
  double margin = 0;  ///< (runner-up objective − optimum) / s, s = det(G)^{1/2g} the lattice unit
  std::vector<ColumnConfidence> columns;
  std::vector<std::string> warnings;  ///< plain language, one per reason the answer is not determined
  bool determined() const { return support == Support::Determined; }
};
/// A column whose transported class is farther than this (relative, G-metric) from the answer's is Completed; set
/// below every wrong answer the other rules let through on bench_robustness (docs/confidence.md, "Calibration").
inline constexpr double kMaxColumnFit = 0.28;
/// A runner-up with evidence below this is a near tie: under Gaussian errors of the measured spread it is at least
/// e^-3 ≈ 5 % as likely as the answer, so the columns in which it differs are ambiguous (point maps only).
inline constexpr double kNearTieEvidence = 3;

/// Whether the map preserves or reverses orientation (docs/orientation.md). A preserving map's homology map
/// satisfies Mᵀ Ω_B M = Ω_A, a reversing one's Mᵀ Ω_B M = −Ω_A (a mirror, a reflection symmetry, a copy with
/// every face flipped).
enum class Orientation { Preserving, Reversing };
/// Auto: solve under both constraints and keep the better answer if it is better by kMinOrientationMargin, else
/// the preserving one (with a warning); the others force one constraint.
enum class OrientationMode { Auto, Preserving, Reversing };
std::string to_string(Orientation o);                   // "preserving" | "reversing"
std::string to_string(OrientationMode m);               // "auto" | "preserving" | "reversing"
OrientationMode parse_orientation_mode(const std::string& name);  // InputError otherwise
/// The form the cohomology map carries: M̄ (±Ω_A) M̄ᵀ = Ω_B, i.e. Ω_A or −Ω_A.
MatrixXi oriented_form(const MatrixXi& omega_a, Orientation o);

/// How the orientation was decided and by how much (docs/orientation.md).
struct OrientationEvidence {
  Orientation orientation = Orientation::Preserving;
  OrientationMode mode = OrientationMode::Auto;
  /// The optimum under the other constraint (or the best found when other_proven is false) and its certified
  /// lower bound; NaN when the other orientation was not solved.
  double other_objective = 0, other_lower_bound = 0;
  bool other_proven = false;
  std::optional<MatrixXi> other_cohomology_map;  ///< the other orientation's best M̄
  /// (other_lower_bound − objective) / s in lattice units s = det(G)^{1/2g}: negative when the other
  /// orientation fits the data better (a forced orientation, or an undecided one reported as preserving).
  double margin = 0;
  /// ⟨C Ω_A Cᵀ, Ω_B⟩ / ⟨Ω_B, Ω_B⟩ of the unconstrained target C: about +1 for a preserving map, −1 for a
  /// reversing one, near 0 when C has shrunk (degraded maps). Reported, not used for the decision.
  double form_sign = 0;
  /// The data decide the orientation: |margin| ≥ kMinOrientationMargin.
  bool decided = false;
};
/// Below this many lattice units between the two orientations' optima, the orientation is not decided by the
/// data (a warning, and the answer is not `determined`): docs/orientation.md.
inline constexpr double kMinOrientationMargin = 1.0;

struct InferOptions {
  TreeCotreeOptions basis_a, basis_b;                            ///< tree-cotree roots
  std::optional<std::vector<std::vector<Index>>> loops_a, loops_b;  ///< user bases (closed vertex sequences)
  Objective objective = Objective::Alignment;
  FormMetric metric = FormMetric::EdgeSum;
  MatchingOptions matching;
  OrientationMode orientation = OrientationMode::Auto;
  /// Resampled inferences for the confidence report (point maps): one without each cross-validation fold of
  /// the correspondences, with the smoothness chosen for the full map (InputMap::resampled_transports).
  bool resample = true;
  /// Eq. (18) with each edge of B weighted, per column, by the transported field's modulus at its two ends
  /// (|z_p| |z_q|): where noisy or contradicting correspondences cancel out, the decoded phase is noise and should
  /// not pull the target C toward a class that does not wind there; fitted with an exact part so that a twist
  /// concentrated in a narrow band keeps its class (docs/robustness.md, section 3). Point maps only (operator maps
  /// transport unit modulus); no effect on the integral objective. Off: the paper's unweighted fit.
  bool modulus_weights = true;
  /// The weighted fit factorizes a |V_B| x |V_B| weighted graph Laplacian per column, for the answer and for each
  /// resample (4 · 2g factorizations; their cost: docs/robustness.md section 3, BENCHMARKS.md "Scaling"). So by
  /// default it is applied only while 2g · |V_B| is at most this (every reference pair is; komainu: 4 · 31k);
  /// 0: no limit.
  Index modulus_weights_max_size = 200000;
  /// Called after each stage with its name and duration in seconds (for progress output).
  std::function<void(const std::string&, double)> on_stage;
};

struct StageTimings {
  double load = 0, basis = 0, harmonic = 0, transport = 0, solve = 0, confidence = 0, total = 0;
};

struct InferResult {
  int genus = 0;
  Objective objective = Objective::Alignment;
  FormMetric metric = FormMetric::EdgeSum;
  bool modulus_weights = false;  ///< InferOptions::modulus_weights as used
  HomologyBasis basis_a, basis_b;
  HarmonicBasis harmonic_a, harmonic_b;
  Eigen::MatrixXcd potentials_a;      ///< periodic potentials z_j = exp(2πiφ_j) of A's forms (|V_A| x 2g)
  Eigen::MatrixXcd potentials_b;      ///< f(z_j): the potentials transported onto B (|V_B| x 2g), unnormalized
                                      ///< (InputMap::transport: the modulus is the transport's confidence)
  Eigen::MatrixXd transported_forms;  ///< f(B_A): |E_B| x 2g decoded images of A's harmonic forms
  Eigen::MatrixXd period_matrix;      ///< ∮_{b_i} f(a_j) (2g x 2g): Eq. (16) before rounding
  MatchingProblem problem;            ///< G and C (C = unconstrained real least-squares cohomology map, modulus-
                                      ///< weighted per column unless InferOptions::modulus_weights is off)
  /// Cohomology map M̄, homology map M = M̄^{-T}, bounds, runner-up, all under the chosen orientation's
  /// constraint (problem.omega_a = oriented_form(Ω_A, orientation.orientation)).
  MatchingResult matching;
  OrientationEvidence orientation;
  /// The part of Eq. (17)/(18) no M̄ can change: objective of Eq. (17)/(18) = matching.objective +
  /// residual_constant, exactly when every weight is 1 (integral objective, operator maps, modulus_weights off).
  double residual_constant = 0;
  TransportStats map_stats;
  AnswerConfidence confidence;
  StageTimings timings;               ///< `load` is left for the caller to fill
};

/// The stages that depend on the surfaces alone (bases, harmonic bases, A's periodic potentials), computed once
/// to infer from several maps between the same pair. Throws InputError when the genera differ (naming both),
/// both are 0, or a user basis is invalid.
struct PreparedPair {
  int genus = 0;
  HomologyBasis basis_a, basis_b;
  HarmonicBasis harmonic_a, harmonic_b;
  Eigen::MatrixXcd potentials_a;
  double basis_seconds = 0, harmonic_seconds = 0;
};
PreparedPair prepare_pair(const Surface& a, const Surface& b, const InferOptions& options = {});

/// Throws InputError when the genera differ (naming both) or a user basis is invalid.
InferResult infer_homology_map(const Surface& a, const Surface& b, const InputMap& map,
                               const InferOptions& options = {});
/// The same from prepared surfaces (options.basis_*, loops_* were used by prepare_pair and are ignored here).
InferResult infer_homology_map(const Surface& a, const Surface& b, const PreparedPair& prepared,
                               const InputMap& map, const InferOptions& options = {});

/// Whether the modulus weights act on this map under these options, the size rule aside (InferOptions::
/// modulus_weights on, a point map, the alignment objective); InferResult::modulus_weights adds the size rule.
bool modulus_weights_act(const InputMap& map, const InferOptions& options);

/// The confidence of an inference (called by infer_homology_map; exposed for tests and benchmarks).
AnswerConfidence assess_confidence(const Surface& b, const PreparedPair& prepared, const InputMap& map,
                                   const InferResult& result, const InferOptions& options);

}  // namespace homap
