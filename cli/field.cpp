// homap field RESULT A_MESH B_MESH [--form FILE | --face-vectors FILE | --coefficients X]
//                                  [--direction-field FILE --n N (--vtpm MAP | --v2v MAP)] [--check] --out DIR
// Carries fields from A to B along an inferred homology map (Sec. 6.3, Fig. 10; docs/fields.md): a harmonic
// field by M̄ = M⁻ᵀ, an n-direction field by its singularities (through the input map) and turning numbers.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.h"
#include "options.h"
#include "homap/error.h"
#include "homap/fields.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "homap/paths.h"
#include "homap/report.h"
#include "number_list.h"
#include "output_dir.h"
#include "result_bases.h"

namespace homap::cli {
namespace {

struct FieldArgs {
  std::string result, mesh_a, mesh_b, form, face_vectors, coefficients, direction_field, vtpm, v2v, out, report;
  int n = 1;
  bool check = false;
  double closedness_tolerance = HarmonicClassOptions{}.closedness_tolerance;
};

std::vector<double> as_list(const Eigen::VectorXd& x) { return {x.data(), x.data() + x.size()}; }
std::vector<int> as_list(const Eigen::VectorXi& x) { return {x.data(), x.data() + x.size()}; }

// Where the singular vertices of A go: the nearest corner of each vertex's image point.
std::vector<Index> vertex_images(const FieldArgs& args, const Surface& a, const Surface& b) {
  if (!args.v2v.empty()) return read_v2v(args.v2v, a, b);
  const VertexToPointMap map = read_vtpm(args.vtpm, a, b);
  std::vector<Index> face;
  std::vector<Eigen::Vector2d> uv;
  for (const SurfacePoint& p : map.image) {
    face.push_back(p.face);
    uv.emplace_back(p.u, p.v);
  }
  return nearest_corners(b, face, uv);
}

nlohmann::json analysis_json(const DirectionFieldAnalysis& r) {
  nlohmann::json cones = nlohmann::json::array();
  for (const Index v : r.singularities()) cones.push_back({{"vertex", v}, {"index", r.vertex_index[v]}});
  return {{"singularities", cones},
          {"turning_numbers", as_list(r.turning_numbers)},
          {"dirichlet_energy", r.dirichlet_energy},
          {"rotation_norm", r.rotation_norm}};
}

int run(const FieldArgs& args) {
  const int harmonic_inputs = !args.form.empty() + !args.face_vectors.empty() + !args.coefficients.empty();
  if (harmonic_inputs > 1) throw InputError("homap field: give at most one of --form, --face-vectors, --coefficients");
  if (harmonic_inputs == 0 && args.direction_field.empty())
    throw InputError("homap field: nothing to transfer: give --form, --face-vectors, --coefficients and/or "
                     "--direction-field");
  if (!args.direction_field.empty() && args.vtpm.empty() == args.v2v.empty())
    throw InputError("homap field: --direction-field needs the input map as exactly one of --vtpm or --v2v (its "
                     "singularities are carried through it)");
  const std::vector<std::string> inputs{args.result, args.mesh_a, args.mesh_b, args.form, args.face_vectors,
                                        args.direction_field, args.vtpm, args.v2v};
  const Surface a = read_surface(args.mesh_a);
  const Surface b = read_surface(args.mesh_b);
  const ResultBases stored = read_result_bases(args.result, a, b);
  // The output directory is created once the inputs are known to be usable, and checked before the work.
  OutputDirectory out_dir(args.out);
  const auto file = [&](const std::string& name) { return out_dir.file(name); };
  for (const char* name : {"field.json", "harmonic_a.ply", "harmonic_b.ply", "direction_a.ply", "direction_b.ply"})
    check_output_path(file(name), inputs);
  if (!args.report.empty()) check_output_path(args.report, inputs);
  // The report: A and B with the fields as glyphs (cones marked), the harmonic field's potential (isolines are
  // orthogonal to the field), the cones as paired points, and the image loops of --check (docs/fields.md "Report").
  ReportInputs report = stored_result_report(stored.result, a, b, false);
  report.title = fmt::format("homap field: {} -> {}", args.mesh_a, args.mesh_b);
  report.samples_label = "cones: A’s cone and its carried vertex on B, same color";
  report.potentials_note = "φ1: potential of the harmonic field on A and of the transferred field on B "
                           "(integral of its 1-form from vertex 0, modulo 1); isolines run orthogonal to the field.";
  const MatrixXi& m = stored.result.homology_map;
  const Index k = m.rows();
  nlohmann::json summary = {{"format", "homap-field"}, {"version", 1}, {"result", args.result},
                            {"mesh_a", args.mesh_a}, {"mesh_b", args.mesh_b}};
  OutputBatch batch;

  if (harmonic_inputs) {
    const HarmonicBasis ha = harmonic_basis(a, stored.basis_a), hb = harmonic_basis(b, stored.basis_b);
    Eigen::VectorXd x;
    std::string source;
    if (!args.form.empty()) {
      HarmonicClassOptions options;
      options.closedness_tolerance = args.closedness_tolerance;
      try {
        x = periods_of_closed_form(a, stored.basis_a, read_edge_form(args.form, a), options);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", args.form, e.what()));
      }
      source = "closed 1-form";
    } else if (!args.face_vectors.empty()) {
      const FaceFieldFile f = read_face_field(args.face_vectors, a);
      if (f.columns != 3)
        throw InputError(fmt::format("{}: --face-vectors needs three components per face, got one", args.face_vectors));
      x = harmonic_coefficients_of_face_vectors(a, ha, MatrixX3d(f.values));
      source = "per-face vectors (L2 projection)";
    } else {
      x = parse_number_list(args.coefficients, k, "--coefficients");
      source = "coefficients";
    }
    const HarmonicField on_a = harmonic_field(a, ha, x);
    const HarmonicField on_b = transfer_harmonic_field(b, hb, m, x);
    report.potentials_a = integrate_potentials(a, on_a.form, 0);
    report.potentials_b = integrate_potentials(b, on_b.form, 0);
    nlohmann::json h = {{"input", source}, {"coefficients_a", as_list(x)}, {"coefficients_b", as_list(on_b.coefficients)}};
    if (args.check) {  // periods along shortest loops in the image classes M e_i
      nlohmann::json checks = nlohmann::json::array();
      double worst = 0;
      for (Index i = 0; i < k; ++i) {
        const Eigen::VectorXi image = m.col(i);
        const Loop loop = shortest_loop_in_class(b, stored.basis_b, image);
        report.image_cycles_b.push_back(loop.empty() ? std::vector<Index>{} : loop_vertices(b, loop));
        const double on_image = integrate_along(b, on_b.form, loop)[0];
        worst = std::max(worst, std::abs(on_image - x[i]));
        checks.push_back({{"loop_a", i}, {"period_a", x[i]}, {"period_on_image", on_image}});
      }
      h["check"] = {{"periods", checks}, {"max_difference", worst}};
      if (Log::level > 0) std::cerr << fmt::format("harmonic: periods along image loops match to {:.3g}\n", worst);
    }
    summary["harmonic"] = h;
    report.fields.push_back({"harmonic field", 1, on_a.vectors, on_b.vectors, {}, {}});
    write_face_field_ply(file("harmonic_a.ply"), a, on_a.vectors);
    write_face_field_ply(file("harmonic_b.ply"), b, on_b.vectors);
    write_face_rows(file("harmonic_b_vectors.txt"), on_b.vectors, "harmonic field on " + args.mesh_b + ": x y z per face");
    write_edge_form(file("harmonic_b_form.txt"), b, on_b.form);
    if (Log::level > 0)
      std::cerr << fmt::format("harmonic field ({}): coefficients on B {}\n", source, nlohmann::json(as_list(on_b.coefficients)).dump());
  }

  if (!args.direction_field.empty()) {
    if (args.n != 1 && args.n != 2 && args.n != 4)
      throw InputError(fmt::format("--n {}: expected 1 (vectors), 2 (lines) or 4 (crosses)", args.n));
    if (stored.result.orientation == Orientation::Reversing)
      throw InputError(fmt::format("{}: the map reverses orientation; direction fields are transferred only along "
                                   "orientation-preserving maps (docs/fields.md)", args.result));
    const FaceFieldFile f = read_face_field(args.direction_field, a);
    Eigen::VectorXd angles = f.columns == 1 ? Eigen::VectorXd(f.values.col(0))
                                            : angles_of_face_vectors(a, MatrixX3d(f.values), args.direction_field);
    const std::vector<Index> images = vertex_images(args, a, b);
    const DirectionFieldTransfer r =
        transfer_direction_field(a, stored.basis_a, b, stored.basis_b, m, angles, args.n, images);
    for (const Index v : r.on_a.singularities()) {
      report.samples_a.push_back(a.position(v));
      report.samples_b.push_back(b.position(images[size_t(v)]));
    }
    if (!r.on_b.unrealized.empty() || !r.on_b.turning_realized)
      throw NumericalError(fmt::format(
          "the field designed on B does not show the prescribed {} ({} vertices differ, first {}): the connection "
          "turns by more than π/n across a dual edge there (B too coarse near a cone?)",
          r.on_b.unrealized.empty() ? "turning numbers" : "singularities", r.on_b.unrealized.size(),
          r.on_b.unrealized.empty() ? -1 : r.on_b.unrealized[0]));
    summary["direction"] = {{"n", args.n},
                            {"on_a", analysis_json(r.on_a)},
                            {"on_b", analysis_json(r.on_b.analysis)},
                            {"turning_numbers_b_prescribed", as_list(r.turning_numbers_b)},
                            {"connection_residual", r.on_b.connection_residual}};
    ReportField direction{fmt::format("{}-direction field", args.n), args.n, face_vectors_of_angles(a, angles),
                          face_vectors_of_angles(b, r.on_b.angles), r.on_a.vertex_index, r.on_b.analysis.vertex_index};
    write_face_field_ply(file("direction_a.ply"), a, direction.vectors_a, direction.index_a);
    write_face_field_ply(file("direction_b.ply"), b, direction.vectors_b, direction.index_b);
    report.fields.push_back(std::move(direction));
    write_face_rows(file("direction_b_angles.txt"), r.on_b.angles,
                    fmt::format("{}-direction field on {}: angle per face (radians) from e1 = unit(V[F1] - V[F0]) "
                                "towards e2 = n x e1", args.n, args.mesh_b));
    if (Log::level > 0)
      std::cerr << fmt::format("direction field (n = {}): {} singularities, turning numbers {} on A -> {} on B, "
                               "Dirichlet energy on B {:.6g}\n",
                               args.n, r.on_a.singularities().size(), nlohmann::json(as_list(r.on_a.turning_numbers)).dump(),
                               nlohmann::json(as_list(r.on_b.analysis.turning_numbers)).dump(),
                               r.on_b.analysis.dirichlet_energy);
  }
  write_atomically(file("field.json"), [&](std::ostream& out) { out << summary.dump(2) << "\n"; });
  if (!args.report.empty()) {
    bool complete = report.image_cycles_b.size() == size_t(k);
    for (const auto& loop : report.image_cycles_b) complete = complete && !loop.empty();
    if (!complete) report.image_cycles_b.clear();  // B's own basis, dashed
    write_report_html(args.report, report);
  }
  batch.commit();
  out_dir.keep();
  if (Log::level > 0) std::cerr << fmt::format("wrote {}\n", args.out);
  return 0;
}

const Registration field_registration{Command{
    "field",
    "Carry a harmonic field and/or an n-direction field from A to B along an inferred homology map",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<FieldArgs>();
      sub.add_option("result", args->result, "result.json written by `homap infer`")->required();
      sub.add_option("mesh_a", args->mesh_a, "mesh A")->required();
      sub.add_option("mesh_b", args->mesh_b, "mesh B")->required();
      sub.add_option("--form", args->form, "closed 1-form on A: `i j value` lines, or one value per edge");
      sub.add_option("--face-vectors", args->face_vectors, "vector field on A: `x y z` per face (its harmonic part)");
      sub.add_option("--coefficients", args->coefficients, "coefficients on A's harmonic basis, e.g. \"1 0 0 0\"");
      sub.add_option("--closedness-tolerance", args->closedness_tolerance,
                     "largest max_f |d1 α| / max_e |α| accepted for --form")
          ->check(finite_in(0, 1, true));
      sub.add_option("--direction-field", args->direction_field,
                     "n-direction field on A: one angle (radians, face frame) or `x y z` per face");
      sub.add_option("--n", args->n, "symmetry of the direction field: 1, 2 or 4");
      sub.add_option("--vtpm", args->vtpm, "input map A -> B (.vtpm) that carries the singularities");
      sub.add_option("--v2v", args->v2v, "input map A -> B (one vertex of B per line) that carries the singularities");
      sub.add_flag("--check", args->check, "verify periods along shortest loops in the image classes on B");
      sub.add_option("--out", args->out, "output directory")->required();
      sub.add_option("--report", args->report,
                     "also write an HTML report: the fields as arrows/lines/crosses on A and B, cones marked");
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace homap::cli
