#pragma once
// Seeing the result: a self-contained interactive HTML report (three.js viewer inlined at build time, geometry
// embedded as base64 binary arrays) and exports of cycles and vertex fields for MeshLab, Blender, ParaView and
// Polyscope. Showing a stored result needs only the result.json (docs/result-format.md) and the two meshes.
#include <Eigen/Core>
#include <array>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "homap/infer.h"
#include "homap/result_format.h"
#include "homap/surface.h"

namespace homap {

/// A per-face tangent field drawn as glyphs at face barycenters (docs/report.md "Fields"): arrows (n = 1),
/// line segments (n = 2) or crosses (n = 4), with its singular vertices marked.
struct ReportField {
  std::string name;  ///< the panel's label, e.g. "harmonic field"
  int n = 1;         ///< symmetry: 1, 2 or 4
  /// Per face (|F| x 3) on A and on B: for n > 1 any one of the n directions. Empty: not drawn on that side.
  MatrixX3d vectors_a, vectors_b;
  /// Per vertex singularity index numerators (index = value / n; |V| values), empty: none marked on that side.
  Eigen::VectorXi index_a, index_b;
};

/// Everything the report shows. Only `a`, `b` and `result` are required.
struct ReportInputs {
  const Surface* a = nullptr;
  const Surface* b = nullptr;
  /// The parsed result.json. Required keys: genus, homology_map (2g x 2g), basis_a, basis_b (2g closed vertex
  /// sequences each, first vertex not repeated). Every other documented key is shown when present.
  nlohmann::json result;
  std::string result_source = "result.json";  ///< prefixes error messages
  /// Correspondence samples as 3D points (samples_a[i] <-> samples_b[i]; drawn with matching colors).
  std::vector<Eigen::Vector3d> samples_a, samples_b;
  /// Periodic potentials as angles in turns (|V| x k; column j on A is carried to column j on B). Only the
  /// fractional part matters; NaN marks a vertex where the potential is undefined (drawn gray).
  Eigen::MatrixXd potentials_a, potentials_b;
  /// Optional: per basis cycle a_j of A a closed vertex loop on B representing f_*([a_j]) (2g loops). When
  /// empty, B shows its own basis cycles (dashed) and the legend reads out f_*[a_j] = Σ_i M_ij [b_i].
  std::vector<std::vector<Index>> image_cycles_b;
  std::string title;  ///< default: "homap: <A source> -> <B source>"
  /// Fields drawn on the surfaces, one panel toggle each (`homap field --report`).
  std::vector<ReportField> fields;
  /// The panel's words for the samples and the potentials when they are not an inference's map samples and
  /// harmonic basis potentials (empty: those).
  std::string samples_label, potentials_note;
};

/// Writes the report (one HTML file, no network needed to view it), atomically. Throws InputError when the
/// result does not fit the meshes (missing or mistyped key, genus mismatch, loop vertex out of range or two
/// consecutive loop vertices not adjacent, sample, potential or field sizes wrong, non-finite values, a field
/// without a name, with n not 1, 2 or 4 or on neither side).
void write_report_html(const std::string& path, const ReportInputs& inputs);
void write_report_html(std::ostream& out, const ReportInputs& inputs);

/// The report of an inference just run: its result (as result_json writes it, errors naming result_source), up
/// to about 4000 of the map's correspondences as samples, the periodic potentials on A and transported onto B,
/// and per basis cycle of A a shortest loop on B in its image class. When that search runs out of its budget the
/// report shows B's basis instead and `note` (if given) says why.
ReportInputs inference_report(const InferResult& result, const Surface& a, const Surface& b, const InputMap& map,
                              const std::string& result_source, std::string* note = nullptr);
/// The report of a stored result (read_result); with `potentials`, the periodic potentials of A's harmonic basis
/// and on B those of the harmonic forms in the classes M̄ e_j the result predicts.
ReportInputs stored_result_report(const StoredResult& result, const Surface& a, const Surface& b, bool potentials);

/// The bundled viewer script embedded in every report (three.js + OrbitControls + homap's viewer).
std::string_view report_viewer_script();

/// Cycles as OBJ polylines: the loop vertices' positions (`v`, each loop's vertices written on their own) and
/// one closed `l` element per loop (first index repeated at the end), grouped as `o cycle_<j>`.
void write_cycles_obj(const std::string& path, const Surface& surface,
                      const std::vector<std::vector<Index>>& loops);

/// Cycles as binary little-endian PLY: element vertex (float x y z) and element edge (int vertex1 vertex2,
/// int cycle, uchar red green blue in the report's palette); one edge per consecutive vertex pair, closed.
void write_cycles_ply(const std::string& path, const Surface& surface,
                      const std::vector<std::vector<Index>>& loops);

/// A named per-vertex scalar field (|V| values).
using VertexField = std::pair<std::string, Eigen::VectorXd>;

/// The mesh as binary little-endian PLY with one float vertex property per field (after x y z) and faces as
/// `list uchar int vertex_indices`. Field names must be non-empty [A-Za-z0-9_], unique and not x, y or z;
/// values may be NaN (undefined), not infinite.
void write_mesh_with_scalars_ply(const std::string& path, const Surface& surface,
                                 const std::vector<VertexField>& fields);

/// RGB (0..255) of cycle j in the report's palette (distinct for the first 10, golden-angle hues after).
std::array<unsigned char, 3> cycle_color(int j);

}  // namespace homap
