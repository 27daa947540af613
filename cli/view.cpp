// homap view RESULT.json A_MESH B_MESH -o report.html [--image-cycles FILE] [--potentials] [--export PREFIX]:
// the interactive HTML report of a result (and viewer exports), without rerunning the inference.
#include <fmt/format.h>
#include <iostream>

#include "command.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/report.h"
#include "homap/result_format.h"

namespace homap::cli {
namespace {

struct ViewArgs {
  std::string result, mesh_a, mesh_b, output, image_cycles, title, export_prefix;
  bool potentials = false;
};

std::vector<VertexField> potential_fields(const Eigen::MatrixXd& phi) {
  std::vector<VertexField> fields;
  for (Eigen::Index j = 0; j < phi.cols(); ++j)
    fields.emplace_back(fmt::format("phi_{}", j + 1), phi.col(j).array() - phi.col(j).array().floor());
  return fields;
}

std::vector<std::string> export_paths(const ViewArgs& args) {
  if (args.export_prefix.empty()) return {};
  const std::string& p = args.export_prefix;
  std::vector<std::string> paths = {p + ".cycles_a.obj", p + ".cycles_a.ply", p + ".cycles_b.obj", p + ".cycles_b.ply"};
  if (args.potentials) paths.insert(paths.end(), {p + ".a.ply", p + ".b.ply"});
  return paths;
}

int run(const ViewArgs& args) {
  const std::vector<std::string> inputs = {args.result, args.mesh_a, args.mesh_b, args.image_cycles};
  check_output_path(args.output, inputs);
  const std::vector<std::string> exports = export_paths(args);
  for (const std::string& path : exports) check_output_path(path, inputs);
  const Surface a = read_surface(args.mesh_a), b = read_surface(args.mesh_b);
  // Validated first, so a result that does not fit the meshes fails before any potential is computed.
  const StoredResult result = read_result(args.result, a, b);
  ReportInputs in = stored_result_report(result, a, b, args.potentials);
  in.title = args.title;
  if (!args.image_cycles.empty()) in.image_cycles_b = read_vertex_loops(args.image_cycles);
  OutputBatch outputs;  // the report and every export, or nothing
  write_report_html(args.output, in);
  if (!exports.empty()) {
    const auto& cycles_a = result.basis_a;
    const auto& cycles_b = in.image_cycles_b.empty() ? result.basis_b : in.image_cycles_b;
    write_cycles_obj(exports[0], a, cycles_a);
    write_cycles_ply(exports[1], a, cycles_a);
    write_cycles_obj(exports[2], b, cycles_b);
    write_cycles_ply(exports[3], b, cycles_b);
    if (args.potentials) {
      write_mesh_with_scalars_ply(exports[4], a, potential_fields(in.potentials_a));
      write_mesh_with_scalars_ply(exports[5], b, potential_fields(in.potentials_b));
    }
  }
  outputs.commit();
  std::cout << "report: " << args.output << "\n";
  for (const auto& f : exports) std::cout << "export: " << f << "\n";
  return 0;
}

const Registration view_registration{Command{
    "view", "interactive HTML report of a result.json (A and B side by side, cycles, matrices) and viewer exports",
    [](CLI::App& sub) {
      auto args = std::make_shared<ViewArgs>();
      sub.add_option("RESULT", args->result, "result.json of homap infer")->required()->check(CLI::ExistingFile);
      sub.add_option("A_MESH", args->mesh_a, "surface A the result was computed on")->required()->check(CLI::ExistingFile);
      sub.add_option("B_MESH", args->mesh_b, "surface B")->required()->check(CLI::ExistingFile);
      sub.add_option("-o,--output", args->output, "the report (one self-contained HTML file)")->required();
      sub.add_option("--image-cycles", args->image_cycles,
                     "loops file on B: per basis cycle a_j of A a loop in the class f_*[a_j] (default: show B's basis "
                     "and read the images out of the matrix)")
          ->check(CLI::ExistingFile);
      sub.add_flag("--potentials", args->potentials,
                   "show periodic potentials: of A's harmonic basis, and on B of the harmonic forms in the classes "
                   "M\u0304 e_j the result predicts (the transported fields come with homap infer --report)");
      sub.add_option("--title", args->title, "page title (default: 'homap: A -> B')");
      sub.add_option("--export", args->export_prefix,
                     "also write PREFIX.cycles_{a,b}.{obj,ply} (polylines; B: image cycles or B's basis) and with "
                     "--potentials PREFIX.{a,b}.ply (mesh + per-vertex phi_j in turns, fractional part)");
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
