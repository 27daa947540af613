#include "homap/infer.h"

#include <Eigen/Cholesky>
#include <chrono>

#include "homap/error.h"
#include "homap/operators.h"
#include "infer/problem.h"

namespace homap {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

HomologyBasis make_basis(const Surface& s, const std::optional<std::vector<std::vector<Index>>>& loops,
                         const TreeCotreeOptions& tree_cotree) {
  return loops ? basis_from_vertex_loops(s, *loops) : tree_cotree_basis(s, tree_cotree);
}

// Diagonal of W on B's edges. The Hodge star's negative cotan weights (obtuse pairs) are clamped to a small
// positive floor so that G stays positive definite.
Eigen::VectorXd form_weights(const Surface& b, FormMetric metric) {
  if (metric == FormMetric::EdgeSum) return Eigen::VectorXd::Ones(b.num_edges());
  Eigen::VectorXd w = cotan_edge_weights(b);
  const double floor = 1e-6 * w.cwiseAbs().mean();
  return w.cwiseMax(floor);
}

}  // namespace

namespace infer_detail {

MatchingProblem matching_problem(const PreparedPair& prepared, const Surface& b, const Eigen::MatrixXd& Y,
                                 Objective objective, FormMetric metric, Orientation orientation,
                                 double* residual_constant, Eigen::MatrixXd* period_matrix,
                                 const Eigen::MatrixXcd* fields) {
  const Index n = 2 * prepared.genus;
  MatchingProblem problem;
  problem.omega_a = oriented_form(prepared.basis_a.intersection_form, orientation);
  problem.omega_b = prepared.basis_b.intersection_form;
  double residual = 0;
  if (objective == Objective::Integral) {
    problem.gram = Eigen::MatrixXd::Identity(n, n);
    problem.target = loop_integrals(b, prepared.basis_b.loops, Y);
  } else {
    const Eigen::VectorXd w = form_weights(b, metric);
    const Eigen::MatrixXd& BB = prepared.harmonic_b.forms;
    const Eigen::MatrixXd WBB = w.asDiagonal() * BB;
    problem.gram = BB.transpose() * WBB;
    problem.gram = 0.5 * (problem.gram + problem.gram.transpose()).eval();
    const Eigen::LLT<Eigen::MatrixXd> llt(problem.gram);
    if (llt.info() != Eigen::Success)
      throw NumericalError("the Gram matrix of B's harmonic basis is not positive definite");
    problem.target = llt.solve(WBB.transpose() * Y);
    const double y_norm = (Y.array().square().colwise() * w.array()).sum();
    residual = std::max(0.0, y_norm - (problem.target.transpose() * problem.gram * problem.target).trace());
    if (fields) problem.target = closed_weighted_targets(b, BB, w, *fields, Y, problem.target);
  }
  if (residual_constant) *residual_constant = residual;
  if (period_matrix) *period_matrix = loop_integrals(b, prepared.basis_b.loops, Y);
  return problem;
}

}  // namespace infer_detail

Objective parse_objective(const std::string& name) {
  if (name == "alignment") return Objective::Alignment;
  if (name == "integral") return Objective::Integral;
  throw InputError("unknown objective '" + name + "' (expected 'alignment' or 'integral')");
}

FormMetric parse_form_metric(const std::string& name) {
  if (name == "edges") return FormMetric::EdgeSum;
  if (name == "hodge") return FormMetric::Hodge;
  throw InputError("unknown form metric '" + name + "' (expected 'edges' or 'hodge')");
}

std::string to_string(Objective objective) { return objective == Objective::Alignment ? "alignment" : "integral"; }
std::string to_string(FormMetric metric) { return metric == FormMetric::EdgeSum ? "edges" : "hodge"; }

PreparedPair prepare_pair(const Surface& a, const Surface& b, const InferOptions& options) {
  if (a.genus() != b.genus())
    throw InputError("genus mismatch: A (" + a.source() + ") has genus " + std::to_string(a.genus()) + ", B (" +
                     b.source() + ") has genus " + std::to_string(b.genus()) +
                     "; a homology map needs surfaces of equal genus");
  const auto report = [&](const std::string& stage, double s) {
    if (options.on_stage) options.on_stage(stage, s);
  };
  PreparedPair p;
  p.genus = a.genus();
  if (p.genus == 0) {  // H1 = 0: the empty basis, nothing to factor
    p.basis_a.intersection_form = p.basis_b.intersection_form = MatrixXi(0, 0);
    p.harmonic_a.forms = Eigen::MatrixXd(a.num_edges(), 0);
    p.harmonic_b.forms = Eigen::MatrixXd(b.num_edges(), 0);
    p.potentials_a = Eigen::MatrixXd(a.num_vertices(), 0);
    return p;
  }
  auto t0 = Clock::now();
  p.basis_a = make_basis(a, options.loops_a, options.basis_a);
  p.basis_b = make_basis(b, options.loops_b, options.basis_b);
  p.basis_seconds = seconds_since(t0);
  report("basis", p.basis_seconds);

  t0 = Clock::now();
  p.harmonic_a = harmonic_basis(a, p.basis_a);
  p.harmonic_b = harmonic_basis(b, p.basis_b);
  p.potentials_a = periodic_potentials(a, p.harmonic_a.forms);
  p.harmonic_seconds = seconds_since(t0);
  report("harmonic", p.harmonic_seconds);
  return p;
}

bool modulus_weights_act(const InputMap& map, const InferOptions& options) {
  // Point maps' transported moduli carry the fit's confidence; operator maps transport unit moduli, and the
  // integral objective has no per-edge fit to weight.
  return options.modulus_weights && options.objective == Objective::Alignment && map.correspondences() != nullptr;
}

InferResult infer_homology_map(const Surface& a, const Surface& b, const InputMap& map, const InferOptions& options) {
  const auto t_start = Clock::now();
  const PreparedPair prepared = prepare_pair(a, b, options);
  InferResult r = infer_homology_map(a, b, prepared, map, options);
  r.timings.total = seconds_since(t_start);
  return r;
}

InferResult infer_homology_map(const Surface& /*a*/, const Surface& b, const PreparedPair& prepared,
                               const InputMap& map, const InferOptions& options) {
  const auto report = [&](const std::string& stage, double s) {
    if (options.on_stage) options.on_stage(stage, s);
  };
  InferResult r;
  r.genus = prepared.genus;
  r.objective = options.objective;
  r.metric = options.metric;
  r.modulus_weights =
      modulus_weights_act(map, options) &&
      (options.modulus_weights_max_size <= 0 || 2 * r.genus * b.num_vertices() <= options.modulus_weights_max_size);
  const auto t_start = Clock::now();
  r.basis_a = prepared.basis_a;
  r.basis_b = prepared.basis_b;
  r.harmonic_a = prepared.harmonic_a;
  r.harmonic_b = prepared.harmonic_b;
  r.timings.basis = prepared.basis_seconds;
  r.timings.harmonic = prepared.harmonic_seconds;

  if (r.genus == 0) {
    // H1 = 0: the homology map is the empty matrix, exactly; the map cannot change that.
    r.map_stats.kind = map.kind();
    r.potentials_a = prepared.potentials_a;
    r.potentials_b = Eigen::MatrixXd(b.num_vertices(), 0);
    r.transported_forms = Eigen::MatrixXd(b.num_edges(), 0);
    r.period_matrix = r.problem.gram = r.problem.target = Eigen::MatrixXd(0, 0);
    r.problem.omega_a = r.problem.omega_b = MatrixXi(0, 0);
    r.matching.cohomology_map = r.matching.homology_map = MatrixXi(0, 0);
    r.matching.proof_seconds = 0;
    r.confidence.support = Support::Determined;
    // The empty map satisfies both constraints: nothing to decide (docs/orientation.md).
    r.orientation.mode = options.orientation;
    r.orientation.orientation =
        options.orientation == OrientationMode::Reversing ? Orientation::Reversing : Orientation::Preserving;
    r.orientation.other_proven = r.orientation.decided = true;
    r.orientation.other_cohomology_map = MatrixXi(0, 0);
    r.timings.total = r.timings.basis + r.timings.harmonic + seconds_since(t_start);
    return r;
  }
  auto t0 = Clock::now();
  r.potentials_a = prepared.potentials_a;
  r.potentials_b = map.transport(r.potentials_a, r.map_stats);
  r.transported_forms = decode_forms(b, r.potentials_b);
  r.period_matrix = loop_integrals(b, r.basis_b.loops, r.transported_forms);
  r.timings.transport = seconds_since(t0);
  report("transport", r.timings.transport);

  t0 = Clock::now();
  infer_detail::OrientedSolve solved = infer_detail::solve_oriented(
      infer_detail::matching_problem(prepared, b, r.transported_forms, options.objective, options.metric,
                                     Orientation::Preserving, &r.residual_constant, nullptr,
                                     r.modulus_weights ? &r.potentials_b : nullptr),
      options.matching, options.orientation);
  r.problem = std::move(solved.problem);
  r.matching = std::move(solved.matching);
  r.orientation = std::move(solved.evidence);
  r.timings.solve = seconds_since(t0);
  report("solve", r.timings.solve);

  t0 = Clock::now();
  r.confidence = assess_confidence(b, prepared, map, r, options);
  r.timings.confidence = seconds_since(t0);
  if (r.confidence.resamples > 0) report("confidence", r.timings.confidence);
  r.timings.total = r.timings.basis + r.timings.harmonic + seconds_since(t_start);
  return r;
}

}  // namespace homap
