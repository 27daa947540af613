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

#include "homap/homeomorphism.h"
#include "homap/layout.h"
#include "homap/infer.h"
#include "homap/maps.h"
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

/// A 3D checkerboard over a reference box (docs/report.md "Textures"): the colour of a point p is its position
/// colour (p normalised in the box, read as RGB, compressed to [0.25, 0.95]) on even cells of a cubic grid of
/// edge `cell` anchored at `low`, and 0.45 times it on odd cells. Carried by a map (each vertex of B coloured by
/// the checker at its image on A) it shows where every point goes, and distortion as squeezed cells.
struct CheckerPattern {
  Eigen::Vector3d low = Eigen::Vector3d::Zero(), high = Eigen::Vector3d::Ones();  ///< the reference box
  double cell = 0.1;                                                                ///< cell edge length
};
/// The pattern on the bounding box of `reference` (|V| x 3) with `cells` cells along its longest side.
CheckerPattern checker_pattern(const MatrixX3d& reference, int cells = 12);
/// RGB (0..255) of the pattern at p (the formula the viewer's shader evaluates per fragment).
std::array<unsigned char, 3> checker_color(const CheckerPattern& pattern, const Eigen::Vector3d& p);

/// A texture carried by a map: per vertex a point of the pattern's reference space, drawn as the checker
/// (interpolated per fragment). On A usually the vertex positions, on B the positions of the vertices' images.
struct ReportTexture {
  std::string name;  ///< the panel's label; empty = no texture
  CheckerPattern pattern;
  MatrixX3d coords_a, coords_b;  ///< |V| x 3 per side; empty: not on that side
};

/// One side of a curve set: polylines given as points of the displayed surface (consecutive points joined by
/// straight segments, drawn just off the surface along the interpolated vertex normals).
struct ReportCurveSide {
  std::vector<std::vector<SurfacePoint>> curves;
  std::vector<int> colors;           ///< palette index (cycle_color) per curve; empty: curve k has color k
  std::vector<SurfacePoint> marks;   ///< points marked by spheres (a root, a layout's nodes)
};
/// Polylines on both surfaces with a color per curve, one panel toggle per set: the cut loops of
/// `homap homeomorphism --report` (the same color for corresponding loops on A and B), or a layout's edges.
struct ReportCurves {
  std::string name;     ///< the panel's label
  bool closed = true;   ///< loops (last point joined to the first) or open paths
  ReportCurveSide a, b; ///< a side without curves and marks is not drawn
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
  /// Curve sets (one toggle each, shown at load) and a checker texture (shown at load when it has a name).
  std::vector<ReportCurves> curves;
  ReportTexture texture;
  bool cycles_visible = true;  ///< false: the basis / image cycles start hidden (their toggle stays)
  /// Extra panel sections: title -> flat JSON object of values (e.g. a homeomorphism's summary).
  std::vector<std::pair<std::string, nlohmann::json>> sections;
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

/// The report of a homeomorphism (`homap homeomorphism --report`) on the original meshes: the result's panel,
/// the cut loops of both sides mapped onto the original surfaces (loop k in color k on A and on B, the roots
/// marked), the checker on A's positions and on B the checker at every vertex's image under b_to_a, the basis
/// cycles hidden at load, and `summary` (homeomorphism.json) as a panel section.
ReportInputs homeomorphism_report(const StoredResult& result, const Surface& a, const Surface& b,
                                  const Homeomorphism& h, const nlohmann::json& summary);

/// The report of a layout transfer (`homap layout --report`) on the original meshes: the result's panel, the
/// layout's paths on both sides as open curves (edge k in color k on A and on B, the nodes marked), the basis
/// cycles hidden at load, and `summary` (layout.json) as a panel section.
ReportInputs layout_report(const StoredResult& result, const Surface& a, const Surface& b, const LayoutTransfer& t,
                           const nlohmann::json& summary);

/// homeomorphism.json (docs/homeomorphism.md "Outputs"): roots, classes (rows), rotation, boundary word, vertices
/// added, embedding quality, smoothing, times; with a non-empty `input_map` (A -> B) also the map's distance to it.
nlohmann::json homeomorphism_summary(const Homeomorphism& h, const Surface& b,
                                     const std::vector<SurfacePoint>& input_map = {});
/// layout.json (docs/layout.md): nodes, tree and cycle edges, cycles, classes (columns), rotation, vertices added;
/// `layout_source` names the layout (its file).
nlohmann::json layout_summary(const LayoutTransfer& t, const std::string& layout_source);

/// Checker colors of a refined mesh of a homeomorphism (`a_side`: A's, by its own positions; else B's, by the
/// positions of its vertices' images on A, refined_vertex_images), with the pattern of homeomorphism_report.
std::vector<std::array<unsigned char, 3>> homeomorphism_checker_colors(const Surface& a, const Homeomorphism& h,
                                                                       bool a_side);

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
/// Open paths (e.g. a layout's edges) in the same PLY format: n - 1 edges per path of n vertices, `cycle` = path
/// index. InputError for a path shorter than 2 vertices, a vertex out of range or non-adjacent consecutive ones.
void write_paths_ply(const std::string& path, const Surface& surface, const std::vector<std::vector<Index>>& paths);

/// A named per-vertex scalar field (|V| values).
using VertexField = std::pair<std::string, Eigen::VectorXd>;

/// The mesh as binary little-endian PLY with one float vertex property per field (after x y z) and faces as
/// `list uchar int vertex_indices`. Field names must be non-empty [A-Za-z0-9_], unique and not x, y or z;
/// values may be NaN (undefined), not infinite.
void write_mesh_with_scalars_ply(const std::string& path, const Surface& surface,
                                 const std::vector<VertexField>& fields);

/// The mesh as binary little-endian PLY with per-vertex colors (uchar red green blue after float x y z; |V|
/// colors) and faces as `list uchar int vertex_indices`: MeshLab, Blender, Open3D show the colors.
void write_mesh_with_colors_ply(const std::string& path, const Surface& surface,
                                const std::vector<std::array<unsigned char, 3>>& colors);

/// RGB (0..255) of cycle j in the report's palette (distinct for the first 10, golden-angle hues after).
std::array<unsigned char, 3> cycle_color(int j);

}  // namespace homap
