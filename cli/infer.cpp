// homap infer A_MESH B_MESH <exactly one map source> [options] -o result.json
#include <chrono>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <limits>

#include "command.h"
#include "options.h"
#include "homap/error.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/limits.h"
#include "homap/map_source.h"
#include "homap/maps.h"
#include "homap/report.h"
#include "homap/result_format.h"

namespace homap::cli {
namespace {

struct InferArgs {
  std::string mesh_a, mesh_b, output, report;
  MapSource source;
  Index root_a = -1, root_b = -1;
  std::string loops_a, loops_b;
  std::string objective = "alignment", metric = "edges", orientation = "auto";
  double time_limit = 60;
  std::string smoothness = "auto";
  bool modulus_weights = false, no_modulus_weights = false;  // neither: the default (on up to a size of B)
  int threads = 0;
};

std::string format_matrix(const MatrixXi& m, const std::string& indent) {
  std::string out;
  for (Index i = 0; i < m.rows(); ++i) {
    out += indent + "[";
    for (Index j = 0; j < m.cols(); ++j) out += fmt::format("{:>3}", m(i, j)) + (j + 1 < m.cols() ? " " : "");
    out += "]\n";
  }
  return out;
}

// Every output location, before the first stage: a bad path must not cost the whole run, nor overwrite an input.
void check_outputs(const InferArgs& o) {
  std::vector<std::string> inputs = o.source.files();
  inputs.insert(inputs.end(), {o.mesh_a, o.mesh_b, o.loops_a, o.loops_b});
  check_output_path(o.output, inputs);
  if (!o.report.empty()) check_output_path(o.report, inputs);
}

int run_infer(const InferArgs& o) {
  const int level = Log::level;
  auto log = [&](int min_level, const std::string& line) {
    if (level >= min_level) std::cerr << line << std::endl;
  };
  check_map_source(o.source);  // usage errors before any mesh is read
  check_outputs(o);
  const auto t_start = std::chrono::steady_clock::now();
  const Surface a = read_surface(o.mesh_a);
  const Surface b = read_surface(o.mesh_b);
  const double t_load = since(t_start);
  log(1, fmt::format("[load]      {:.3f} s  A: {} V, {} F, genus {};  B: {} V, {} F, genus {}", t_load,
                     a.num_vertices(), a.num_faces(), a.genus(), b.num_vertices(), b.num_faces(), b.genus()));
  if (a.genus() != b.genus())
    throw InputError(fmt::format("genus mismatch: A ({}) has genus {}, B ({}) has genus {}", o.mesh_a, a.genus(),
                                 o.mesh_b, b.genus()));

  InferOptions options;
  options.basis_a.root = o.root_a;
  options.basis_b.root = o.root_b;
  if (!o.loops_a.empty()) options.loops_a = read_vertex_loops(o.loops_a);
  if (!o.loops_b.empty()) options.loops_b = read_vertex_loops(o.loops_b);
  options.objective = parse_objective(o.objective);
  options.metric = parse_form_metric(o.metric);
  options.orientation = parse_orientation_mode(o.orientation);
  if (o.modulus_weights) options.modulus_weights_max_size = 0;  // asked for: at any size
  if (o.no_modulus_weights) options.modulus_weights = false;
  options.matching.time_limit = o.time_limit;
  options.matching.threads = o.threads;
  double last_progress = 0;
  options.matching.progress = [&](double elapsed, double best, double bound, long long nodes) {
    if (level >= 1 && elapsed - last_progress >= 1.0) {
      last_progress = elapsed;
      std::cerr << fmt::format("[solve]     {:.1f} s  best {:.6g}  bound {:.6g}  nodes {}", elapsed, best, bound,
                               nodes)
                << std::endl;
    }
  };
  options.on_stage = [&](const std::string& stage, double seconds) {
    log(1, fmt::format("[{}]{:>{}}{:.3f} s", stage, "", std::max(1, 10 - int(stage.size())), seconds));
  };

  auto t0 = std::chrono::steady_clock::now();
  TransportOptions transport;
  transport.automatic_smoothness = o.smoothness == "auto";
  if (!transport.automatic_smoothness) transport.smoothness_weight = std::stod(o.smoothness);
  const auto map = make_input_map(o.source, a, b, transport);
  const double t_map = since(t0);
  log(2, fmt::format("[map]       {:.3f} s  (reading and factorizing)", t_map));

  InferResult r = infer_homology_map(a, b, *map, options);
  if (modulus_weights_act(*map, options) && !r.modulus_weights)
    log(1, fmt::format("note:       modulus weights off: 2g x B's vertices = {} > {}; --modulus-weights applies them",
                       2 * r.genus * b.num_vertices(), options.modulus_weights_max_size));
  r.timings.load = t_load + t_map;
  r.timings.transport += t_map;
  r.timings.total = since(t_start);
  log(1, fmt::format("[result]    status {}, objective {:.6g}, lower bound {:.6g}, nodes {}",
                     to_string(r.matching.status), r.matching.objective, r.matching.lower_bound, r.matching.nodes));
  if (r.matching.runner_up)
    log(1, fmt::format("            runner-up objective {:.6g} ({:.3g}x the optimum), differs in column(s) {}",
                       r.matching.runner_up_objective,
                       r.matching.runner_up_objective / std::max(r.matching.objective, 1e-300),
                       fmt::join(r.matching.runner_up_differing_columns, ", ")));
  if (const auto& al = r.map_stats.alignment)
    log(1, fmt::format("[align]     {} ({}), scale {:.4g}, rms residual {:.4g} (rigid {:.4g}, similarity {:.4g})",
                       al->model, al->chosen_automatically ? "chosen by residual" : "as requested", al->scale,
                       al->rms_residual, al->rigid_rms, al->similarity_rms));
  if (r.genus == 0) {
    log(1, "[orientation] nothing to decide (genus 0: the empty map satisfies both constraints)");
  } else {
    const OrientationEvidence& e = r.orientation;
    log(1, fmt::format("[orientation] {} ({}; the best {} answer: objective {:.6g}, margin {:.3g} lattice units{})",
                       to_string(e.orientation), e.mode == OrientationMode::Auto ? "from the data" : "forced",
                       to_string(e.orientation == Orientation::Preserving ? Orientation::Reversing
                                                                          : Orientation::Preserving),
                       e.other_objective, e.margin, e.decided ? "" : ", not decided"));
  }
  {
    std::string columns;
    for (const ColumnConfidence& c : r.confidence.columns) columns += " " + to_string(c.support);
    log(1, fmt::format("[confidence] {} (columns:{}; {} resamples)", to_string(r.confidence.support), columns,
                       r.confidence.resamples));
    for (const std::string& w : r.confidence.warnings) log(1, "warning:    " + w);
  }
  log(2, fmt::format("            map: {} samples, {} clamped, {} filled, {} near zero, smoothness {:g}, {:.0f} % "
                     "consistent with their neighbours",
                     r.map_stats.samples, r.map_stats.clamped, r.map_stats.filled, r.map_stats.near_zero,
                     r.map_stats.smoothness, 100 * r.map_stats.inlier_share));

  const std::string json = result_json(r, a, b);
  OutputBatch outputs;  // result.json and the report: both or neither
  write_atomically(o.output, [&](std::ostream& out) { out << json; });
  if (!o.report.empty()) {
    std::string note;
    write_report_html(o.report, inference_report(r, a, b, *map, o.output, &note));
    if (!note.empty()) log(1, "[report]    " + note);
  }
  outputs.commit();
  if (!o.report.empty()) log(1, "[report]    " + o.report);
  std::cout << "homology map M (A's basis -> B's basis), orientation " << to_string(r.orientation.orientation)
            << ", status " << to_string(r.matching.status) << ":\n"
            << format_matrix(r.matching.homology_map, "  ") << "result: " << o.output << "\n";
  if (!o.report.empty()) std::cout << "report: " << o.report << "\n";
  return 0;
}

const Registration infer_registration{Command{
    "infer", "Infer the homology map A -> B from an input map; writes result.json (docs/result-format.md)",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<InferArgs>();
      sub.add_option("A_MESH", o->mesh_a, "source surface A (OBJ/OFF/PLY)")->required()->check(CLI::ExistingFile);
      sub.add_option("B_MESH", o->mesh_b, "target surface B (OBJ/OFF/PLY)")->required()->check(CLI::ExistingFile);
      sub.add_option("-o,--output", o->output, "result JSON")->required();
      auto* g = sub.add_option_group("map source", "exactly one");
      g->add_option("--vtpm", o->source.vtpm, "vertex-to-point map A -> B (.vtpm)")->check(CLI::ExistingFile);
      g->add_option("--v2v", o->source.v2v, "vertex-to-vertex map: one B vertex (or -1) per line per A vertex")
          ->check(CLI::ExistingFile);
      g->add_option("--p2p-21", o->source.p2p_21, "the other direction (pyFM's p2p_21): one A vertex (or -1) per line per B vertex")
          ->check(CLI::ExistingFile);
      g->add_option("--landmarks", o->source.landmarks, "paired landmark files on A and B (.pinned or .vts)")
          ->expected(2)
          ->check(CLI::ExistingFile);
      g->add_option("--landmark-pairs", o->source.landmark_pairs, "one file of 'vertex_A vertex_B' lines")
          ->check(CLI::ExistingFile);
      g->add_option("--samples", o->source.samples, "sample correspondences 'fa ua va fb ub vb' per line")
          ->check(CLI::ExistingFile);
      g->add_option("--fmap", o->source.fmap, "functional map C (k_B x k_A, A -> B; text or .npy)")->check(CLI::ExistingFile);
      g->add_option("--softmap", o->source.softmap, "soft map (Matrix Market, |V_B| x |V_A| rows of weights)")
          ->check(CLI::ExistingFile);
      g->add_flag("--project", o->source.project, "closest-point projection of A's vertices onto B");
      sub.add_option("--fmap-bases", o->source.fmap_bases, "bases PHI_A (|V_A| x k_A) and PHI_B (|V_B| x k_B)")
          ->expected(2)
          ->check(CLI::ExistingFile);
      sub.add_option("--fmap-eigen", o->source.fmap_eigen, "compute both bases: first K cotan-Laplacian eigenfunctions")
          ->check(CLI::PositiveNumber);
      sub.add_flag("--fmap-transposed", o->source.fmap_transposed, "the C file stores the k_A x k_B transpose");
      sub.add_flag("--softmap-transposed", o->source.softmap_transposed, "the soft map file is |V_A| x |V_B|");
      sub.add_option("--align-landmarks", o->source.align_landmarks, "with --project: rigid alignment from landmarks")
          ->expected(2)
          ->check(CLI::ExistingFile);
      sub.add_flag("--align-scale", o->source.align_scale,
                   "with --align-landmarks: always fit a uniform scale (default: when it pays, see docs/maps.md)");
      sub.add_flag("--align-rigid", o->source.align_rigid, "with --align-landmarks: never fit a scale");
      sub.add_option("--root-a", o->root_a, "root vertex of A's tree-cotree basis (default: nearest the centroid)")
          ->check(CLI::Range(0, std::numeric_limits<Index>::max()));
      sub.add_option("--root-b", o->root_b, "root vertex of B's tree-cotree basis")
          ->check(CLI::Range(0, std::numeric_limits<Index>::max()));
      sub.add_option("--loops-a", o->loops_a, "user basis on A: 2g closed vertex loops, one per line")
          ->check(CLI::ExistingFile);
      sub.add_option("--loops-b", o->loops_b, "user basis on B")->check(CLI::ExistingFile);
      sub.add_option("--objective", o->objective, "alignment (Eq. 18, default) | integral (Eq. 17)")
          ->check(CLI::IsMember({"alignment", "integral"}));
      sub.add_option("--metric", o->metric, "inner product of 1-forms in Eq. 18: edges (default) | hodge")
          ->check(CLI::IsMember({"edges", "hodge"}));
      sub.add_option("--orientation", o->orientation,
                     "auto (default: decided by the data) | preserving (Mᵀ Ω_B M = Ω_A) | reversing (= −Ω_A)")
          ->check(CLI::IsMember({"auto", "preserving", "reversing"}));
      sub.add_option("--time-limit", o->time_limit, "solver time limit in seconds (default 60)")
          ->check(finite_in(0, 1e9));
      sub.add_option("--threads", o->threads, "solver threads (0: one per core, default; same answer for any)")
          ->check(CLI::Range(0, MatchingOptions::kMaxThreads));
      sub.add_option("--smoothness", o->smoothness,
                     "weight of the harmonic regularizer in transport: auto (default: chosen per point map by "
                     "cross-validation) or a number in (0, 1e6]")
          ->check(auto_or_finite_in(0, limits::kMaxSmoothness));
      auto* weights = sub.add_flag(
          "--modulus-weights", o->modulus_weights,
          "point maps: weight Eq. 18's fit by the transported fields' modulus, with an exact part that keeps "
          "twists in narrow bands (keeps thin handles under noise; columns where the plain fit answers otherwise "
          "are reported ambiguous; docs/robustness.md). Default: on while 2g times B's vertices is at most " +
              std::to_string(InferOptions{}.modulus_weights_max_size) +
              " (the fit factorizes 4 * 2g Laplacians of B); this flag: at any size");
      sub.add_flag("--no-modulus-weights", o->no_modulus_weights, "the paper's plain fit of Eq. 18")
          ->excludes(weights);
      sub.add_option("--report", o->report, "also write a self-contained interactive HTML report");
      return [o] { return run_infer(*o); };
    }}};

}  // namespace
}  // namespace homap::cli
