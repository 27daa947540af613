// homeomorphism.json and layout.json (docs/homeomorphism.md, docs/layout.md): the summaries the CLI writes next
// to its outputs and the reports show as a panel section; one place, so the CLI and Python write the same.
#include "homap/report.h"

namespace homap {
namespace {

nlohmann::json rows_of(const MatrixXi& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json columns_of(const MatrixXi& m) {
  nlohmann::json cols = nlohmann::json::array();
  for (Index j = 0; j < m.cols(); ++j) cols.push_back(std::vector<int>(m.col(j).data(), m.col(j).data() + m.rows()));
  return cols;
}

}  // namespace

nlohmann::json homeomorphism_summary(const Homeomorphism& h, const Surface& b,
                                     const std::vector<SurfacePoint>& input_map) {
  nlohmann::json summary;
  summary["format"] = "homap-homeomorphism";
  summary["version"] = 1;
  summary["homology_constraint"] = h.cut.homology_constrained;
  summary["classes_match"] = h.cut.classes_match;
  summary["root_a"] = h.cut.a.root;
  summary["root_b"] = h.cut.b.root;
  summary["classes_a"] = rows_of(h.cut.a.classes);
  summary["classes_b"] = rows_of(h.cut.b.classes);
  summary["rotation"] = h.cut.a.rotation;
  summary["boundary_word"] = h.cut.a.boundary_word;
  summary["vertices_added_a"] = h.cut.a.vertices_added();
  summary["vertices_added_b"] = h.cut.b.vertices_added();
  summary["min_area_ratio_a"] = h.embedding_a.min_area_ratio;
  summary["min_area_ratio_b"] = h.embedding_b.min_area_ratio;
  summary["smoothing"] = {{"iterations_a", h.smoothing_a.iterations},
                          {"iterations_b", h.smoothing_b.iterations},
                          {"stretch_a_before", h.smoothing_a.stretch_before},
                          {"stretch_a", h.smoothing_a.stretch_after},
                          {"stretch_b_before", h.smoothing_b.stretch_before},
                          {"stretch_b", h.smoothing_b.stretch_after},
                          {"pull_steps", h.pull.steps},
                          {"pull_residual_before", h.pull.residual_before},
                          {"pull_residual", h.pull.residual_after}};
  if (!input_map.empty()) {
    const MapDistance d = map_distance(b, h.a_to_b, input_map);
    summary["distance_to_vtpm"] = {{"mean", d.mean}, {"max", d.max}};
  }
  summary["seconds"] = {{"cut", h.cut_seconds}, {"embed", h.embed_seconds}, {"locate", h.locate_seconds}};
  return summary;
}

nlohmann::json layout_summary(const LayoutTransfer& t, const std::string& layout_source) {
  return {{"format", "homap-layout"},
          {"version", 1},
          {"layout", layout_source},
          {"homology_constraint", t.homology_constrained},
          {"classes_match", t.classes_match},
          {"nodes_a", t.a.nodes},
          {"nodes_b", t.b.nodes},
          {"tree_edges", t.tree_edges},
          {"cycle_edges", t.cycle_edges},
          {"cycles", t.cycles},
          {"classes_a", columns_of(t.a.cycle_classes)},
          {"classes_b", columns_of(t.b.cycle_classes)},
          {"rotation", t.a.rotation},
          {"vertices_added_a", t.a.vertices_added()},
          {"vertices_added_b", t.b.vertices_added()},
          {"seconds", t.seconds}};
}

}  // namespace homap
