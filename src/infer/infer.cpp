#include "homap/infer.h"

#include <Eigen/Cholesky>
#include <chrono>
#include <nlohmann/json.hpp>

#include "homap/error.h"
#include "homap/operators.h"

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

template <typename Matrix>
nlohmann::json to_json(const Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json basis_json(const Surface& s, const HomologyBasis& basis) {
  nlohmann::json loops = nlohmann::json::array();
  for (const Loop& loop : basis.loops) loops.push_back(loop_vertices(s, loop));
  return loops;
}

}  // namespace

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

InferResult infer_homology_map(const Surface& a, const Surface& b, const InputMap& map, const InferOptions& options) {
  if (a.genus() != b.genus())
    throw InputError("genus mismatch: A (" + a.source() + ") has genus " + std::to_string(a.genus()) + ", B (" +
                     b.source() + ") has genus " + std::to_string(b.genus()) +
                     "; a homology map needs surfaces of equal genus");
  if (a.genus() == 0)
    throw InputError("both surfaces have genus 0: H1 is trivial, there is no homology map to infer");
  const auto report = [&](const std::string& stage, double s) {
    if (options.on_stage) options.on_stage(stage, s);
  };
  InferResult r;
  r.genus = a.genus();
  r.objective = options.objective;
  r.metric = options.metric;
  const auto t_start = Clock::now();

  auto t0 = Clock::now();
  r.basis_a = make_basis(a, options.loops_a, options.basis_a);
  r.basis_b = make_basis(b, options.loops_b, options.basis_b);
  r.timings.basis = seconds_since(t0);
  report("basis", r.timings.basis);

  t0 = Clock::now();
  r.harmonic_a = harmonic_basis(a, r.basis_a);
  r.harmonic_b = harmonic_basis(b, r.basis_b);
  r.timings.harmonic = seconds_since(t0);
  report("harmonic", r.timings.harmonic);

  t0 = Clock::now();
  r.potentials_a = periodic_potentials(a, r.harmonic_a.forms);
  r.potentials_b = map.transport(r.potentials_a, r.map_stats);
  r.transported_forms = decode_forms(b, r.potentials_b);
  r.period_matrix = loop_integrals(b, r.basis_b.loops, r.transported_forms);
  r.timings.transport = seconds_since(t0);
  report("transport", r.timings.transport);

  t0 = Clock::now();
  const Index n = 2 * r.genus;
  r.problem.omega_a = r.basis_a.intersection_form;
  r.problem.omega_b = r.basis_b.intersection_form;
  if (options.objective == Objective::Integral) {
    r.problem.gram = Eigen::MatrixXd::Identity(n, n);
    r.problem.target = r.period_matrix;
    r.residual_constant = 0;
  } else {
    // ‖B_B M̄ − Y‖²_W = Σ_j (m_j − c_j)ᵀ G (m_j − c_j) + const with G = B_Bᵀ W B_B, C = G⁻¹ B_Bᵀ W Y.
    const Eigen::VectorXd w = form_weights(b, options.metric);
    const Eigen::MatrixXd& BB = r.harmonic_b.forms;
    const Eigen::MatrixXd& Y = r.transported_forms;
    const Eigen::MatrixXd WBB = w.asDiagonal() * BB;
    r.problem.gram = BB.transpose() * WBB;
    r.problem.gram = 0.5 * (r.problem.gram + r.problem.gram.transpose()).eval();
    const Eigen::LLT<Eigen::MatrixXd> llt(r.problem.gram);
    if (llt.info() != Eigen::Success)
      throw NumericalError("the Gram matrix of B's harmonic basis is not positive definite");
    r.problem.target = llt.solve(WBB.transpose() * Y);
    const double y_norm = (Y.array().square().colwise() * w.array()).sum();
    r.residual_constant = std::max(0.0, y_norm - (r.problem.target.transpose() * r.problem.gram *
                                                  r.problem.target).trace());
  }
  r.matching = solve_symplectic_matching(r.problem, options.matching);
  r.timings.solve = seconds_since(t0);
  report("solve", r.timings.solve);
  r.timings.total = seconds_since(t_start);
  return r;
}

std::string result_json(const InferResult& r, const Surface& a, const Surface& b) {
  nlohmann::json j;
  j["genus"] = r.genus;
  j["homology_map"] = to_json(r.matching.homology_map);
  j["cohomology_map"] = to_json(r.matching.cohomology_map);
  j["intersection_form_a"] = to_json(r.basis_a.intersection_form);
  j["intersection_form_b"] = to_json(r.basis_b.intersection_form);
  j["basis_a"] = basis_json(a, r.basis_a);
  j["basis_b"] = basis_json(b, r.basis_b);
  j["unconstrained_cohomology_map"] = to_json(r.problem.target);
  j["period_matrix"] = to_json(r.period_matrix);
  j["objective"] = r.matching.objective;
  j["lower_bound"] = r.matching.lower_bound;
  j["residual_constant"] = r.residual_constant;
  j["status"] = to_string(r.matching.status);
  if (r.matching.runner_up)
    j["runner_up"] = {{"cohomology_map", to_json(*r.matching.runner_up)},
                      {"objective", r.matching.runner_up_objective}};
  else
    j["runner_up"] = nullptr;
  j["runner_up_lower_bound"] = r.matching.runner_up_objective;
  j["uninformative_columns"] = r.matching.uninformative_columns;
  j["settings"] = {{"objective", to_string(r.objective)}, {"metric", to_string(r.metric)}};
  j["solver"] = {{"nodes", r.matching.nodes},
                 {"seconds", r.matching.seconds},
                 {"gram", to_json(r.problem.gram)}};
  j["map"] = {{"kind", r.map_stats.kind},
              {"samples", r.map_stats.samples},
              {"clamped", r.map_stats.clamped},
              {"filled", r.map_stats.filled},
              {"near_zero", r.map_stats.near_zero}};
  j["harmonic_residuals"] = {
      {"a", {{"closedness", r.harmonic_a.closedness_residual},
             {"coclosedness", r.harmonic_a.coclosedness_residual},
             {"duality", r.harmonic_a.duality_residual}}},
      {"b", {{"closedness", r.harmonic_b.closedness_residual},
             {"coclosedness", r.harmonic_b.coclosedness_residual},
             {"duality", r.harmonic_b.duality_residual}}}};
  j["timings"] = {{"load", r.timings.load},           {"basis", r.timings.basis},
                  {"harmonic", r.timings.harmonic},   {"transport", r.timings.transport},
                  {"solve", r.timings.solve},         {"total", r.timings.total}};
  return j.dump(1) + "\n";
}

}  // namespace homap
