// homap homeomorphism result.json A_MESH B_MESH -o OUT_DIR [--no-homology-constraint] [--root-a V] [--root-b V]
//                     [--vtpm MAP] [--report OUT.html] [--smooth N] [--pull N]
// Compatible cut graphs and a bijective map A <-> B with the inferred homology map (docs/homeomorphism.md).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "output_dir.h"
#include "homap/error.h"
#include "homap/homeomorphism.h"
#include "homap/io.h"
#include "homap/report.h"
#include "homap/result_format.h"

namespace homap::cli {
namespace {

struct HomeomorphismArgs {
  std::string result, mesh_a, mesh_b, output, vtpm, report;
  Index root_a = -1, root_b = -1;
  bool no_constraint = false;
  int smooth = 0, pull = 0;
};

HomologyBasis stored_basis(const Surface& s, const std::vector<std::vector<Index>>& loops, const std::string& path,
                           const char* name) {
  try {
    return basis_from_vertex_loops(s, loops);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: \"{}\" does not fit {} (wrong mesh?): {}", path, name, s.source(), e.what()));
  }
}

void write_loops(const std::string& path, const LoopSystem& side, const std::string& what) {
  write_atomically(path, [&](std::ostream& out) {
    out << fmt::format("# homap homeomorphism: cut loops on {} (the refined mesh), root {}\n", what, side.root);
    out << "# one closed vertex sequence per loop (0-based, first vertex not repeated)\n";
    for (std::size_t k = 0; k < side.loops.size(); ++k)
      out << fmt::format("# loop {}: class {}\n{}\n", k, std::vector<int>(side.classes.col(Index(k)).data(),
                                                                           side.classes.col(Index(k)).data() + side.classes.rows()),
                         fmt::join(side.loops[k], " "));
  });
}

int run(const HomeomorphismArgs& args) {
  namespace fs = std::filesystem;
  const std::vector<std::string> inputs = {args.result, args.mesh_a, args.mesh_b};
  if (fs::exists(args.output) && !fs::is_directory(args.output))
    throw InputError(fmt::format("{}: the output must be a directory", args.output));
  const nlohmann::json doc = read_json_file(args.result);
  const Surface a = read_surface(args.mesh_a);
  const Surface b = read_surface(args.mesh_b);
  if (a.genus() != b.genus())
    throw InputError(fmt::format("genus mismatch: A ({}) has genus {}, B ({}) has genus {}", args.mesh_a, a.genus(),
                                 args.mesh_b, b.genus()));
  const StoredResult result = parse_result(doc, args.result, a, b);
  if (result.orientation == Orientation::Reversing)
    throw InputError(fmt::format("{}: the result is orientation-reversing; the homeomorphism construction needs an "
                                 "orientation-preserving map (mirror one mesh first)",
                                 args.result));
  const HomologyBasis basis_a = stored_basis(a, result.basis_a, args.result, "basis_a");
  const HomologyBasis basis_b = stored_basis(b, result.basis_b, args.result, "basis_b");
  const MatrixXi& m = result.homology_map;
  if (m.transpose() * basis_b.intersection_form * m != basis_a.intersection_form)
    throw InputError(fmt::format("{}: \"homology_map\" M does not satisfy Mᵀ Ω_B M = Ω_A for the stored bases",
                                 args.result));
  if (args.root_a >= a.num_vertices())
    throw InputError(fmt::format("--root-a {}: {} has {} vertices", args.root_a, args.mesh_a, a.num_vertices()));
  if (args.smooth < 0)
    throw InputError(fmt::format("--smooth {}: the number of smoothing iterations must be >= 0", args.smooth));
  if (args.pull < 0) throw InputError(fmt::format("--pull {}: the number of pull rounds must be >= 0", args.pull));
  if (args.pull > 0 && args.vtpm.empty())
    throw InputError("--pull needs --vtpm (the input map whose images B's embedding is pulled toward)");
  if (args.root_b >= b.num_vertices())
    throw InputError(fmt::format("--root-b {}: {} has {} vertices", args.root_b, args.mesh_b, b.num_vertices()));

  std::vector<std::string> all_inputs = inputs;
  if (!args.vtpm.empty()) all_inputs.push_back(args.vtpm);
  // The report is checked before the output directory is made (a bad path leaves nothing), unless it goes into it.
  const bool report_in_output = !args.report.empty() && lies_in(args.report, args.output);
  if (!args.report.empty() && !report_in_output) check_output_path(args.report, all_inputs);

  // A failed run (a bad --vtpm, a construction that fails) removes the directory it created.
  OutputDirectory out_dir(args.output);
  const auto out = [&](const char* name) { return (fs::path(args.output) / name).string(); };
  const std::vector<std::string> files = {out("a_to_b.vtpm"), out("b_to_a.vtpm"), out("a_refined.obj"),
                                          out("b_refined.obj"),  out("loops_a.txt"), out("loops_b.txt"),
                                          out("homeomorphism.json")};
  // Viewer exports (docs/homeomorphism.md "Report and exports"): the cut loops as polylines, the refined meshes
  // with the checker carried from A as vertex colors.
  const std::vector<std::string> exports = {out("cut_loops_a.obj"), out("cut_loops_b.obj"), out("cut_loops_a.ply"),
                                            out("cut_loops_b.ply"), out("a_refined_checker.ply"),
                                            out("b_refined_checker.ply")};
  for (const auto& f : exports) check_output_path(f, all_inputs);
  if (report_in_output) check_output_path(args.report, all_inputs);
  for (const auto& f : files) check_output_path(f, all_inputs);

  HomeomorphismOptions options;
  options.cut.homology_constraint = !args.no_constraint;
  options.cut.root_a = args.root_a >= 0 ? args.root_a : default_root(a);
  options.cut.root_b = args.root_b;
  options.smoothing = args.smooth;
  std::vector<SurfacePoint> input_map;
  if (!args.vtpm.empty()) input_map = read_vtpm(args.vtpm, a, b).image;
  if (args.pull > 0) options.targets = input_map, options.pull_rounds = args.pull;
  if (options.cut.root_b < 0 && !args.vtpm.empty()) {
    // The root's image under the input map: the corner of its image triangle with the largest coordinate.
    const SurfacePoint p = input_map[options.cut.root_a];
    if (p.face < 0)
      throw InputError(fmt::format("{}: vertex {} (the root on A) has no image; pass --root-b", args.vtpm,
                                   options.cut.root_a));
    const double w[3] = {1 - p.u - p.v, p.u, p.v};
    options.cut.root_b = b.F()(p.face, int(std::max_element(w, w + 3) - w));
  }
  const Homeomorphism h = homeomorphism(a, basis_a, b, basis_b, m, options);

  OutputBatch batch;  // every file or none
  write_vtpm(out("a_to_b.vtpm"), b, h.a_to_b);
  write_vtpm(out("b_to_a.vtpm"), a, h.b_to_a);
  write_mesh(out("a_refined.obj"), h.cut.a.mesh.surface.V(), h.cut.a.mesh.surface.F());
  write_mesh(out("b_refined.obj"), h.cut.b.mesh.surface.V(), h.cut.b.mesh.surface.F());
  write_loops(out("loops_a.txt"), h.cut.a, "A");
  write_loops(out("loops_b.txt"), h.cut.b, "B");
  const nlohmann::json summary = homeomorphism_summary(h, b, input_map);
  write_atomically(out("homeomorphism.json"), [&](std::ostream& o) { o << summary.dump(2) << "\n"; });
  write_cycles_obj(exports[0], h.cut.a.mesh.surface, h.cut.a.loops);
  write_cycles_obj(exports[1], h.cut.b.mesh.surface, h.cut.b.loops);
  write_cycles_ply(exports[2], h.cut.a.mesh.surface, h.cut.a.loops);
  write_cycles_ply(exports[3], h.cut.b.mesh.surface, h.cut.b.loops);
  write_mesh_with_colors_ply(exports[4], h.cut.a.mesh.surface, homeomorphism_checker_colors(a, h, true));
  write_mesh_with_colors_ply(exports[5], h.cut.b.mesh.surface, homeomorphism_checker_colors(a, h, false));
  if (!args.report.empty()) write_report_html(args.report, homeomorphism_report(result, a, b, h, summary));
  batch.commit();
  out_dir.keep();
  if (Log::level > 0) {
    std::cerr << fmt::format("cut graphs: root {} on A, {} on B; boundary word {}; vertices added A {}, B {}\n",
                             h.cut.a.root, h.cut.b.root, h.cut.a.boundary_word, h.cut.a.vertices_added(),
                             h.cut.b.vertices_added());
    if (!args.report.empty()) std::cerr << "report: " << args.report << "\n";
    if (!h.cut.classes_match)
      std::cerr << "note: without the homology constraint B's loops are not in the classes M h (the map's homology "
                   "map is not M)\n";
    std::cerr << fmt::format("wrote {}/{{a_to_b.vtpm, b_to_a.vtpm, a_refined.obj, b_refined.obj, loops_a.txt, "
                             "loops_b.txt, homeomorphism.json, cut_loops_{{a,b}}.{{obj,ply}}, "
                             "{{a,b}}_refined_checker.ply}} ({:.2f} s cut, {:.2f} s embed, {:.2f} s locate)\n",
                             args.output, h.cut_seconds, h.embed_seconds, h.locate_seconds);
  }
  return 0;
}

const Registration homeomorphism_registration{Command{
    "homeomorphism",
    "A bijective map A <-> B with the inferred homology map (compatible cut graphs + Tutte overlay)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<HomeomorphismArgs>();
      sub.add_option("result", args->result, "result.json written by `homap infer`")->required();
      sub.add_option("mesh_a", args->mesh_a, "mesh A")->required();
      sub.add_option("mesh_b", args->mesh_b, "mesh B")->required();
      sub.add_option("-o,--output", args->output, "output directory (created if missing)")->required();
      sub.add_flag("--no-homology-constraint", args->no_constraint,
                   "B's loops: shortest in any independent class (the paper's comparison; loses twists)");
      sub.add_option("--root-a", args->root_a, "root vertex on A (default: closest to the centroid)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--root-b", args->root_b,
                     "root vertex on B (default: the root's image under --vtpm, else the closest vertex in space)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--vtpm", args->vtpm, "the input map A -> B (.vtpm), to place B's root");
      sub.add_option("--smooth", args->smooth,
                     "smooth both disk embeddings: up to N stretch-minimizing Tutte solves (bijective; default 0)");
      sub.add_option("--pull", args->pull,
                     "pull B's embedding toward the --vtpm map: N fit + flip-free line-search rounds (default 0)");
      sub.add_option("--report", args->report,
                     "also write an HTML report: cut loops on A and B, a checkerboard on A carried to B");
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
