// Bindings of the layout stage (include/homap/layout.h). Registered from bindings.cpp; shapes and ranges are
// validated in python/homap/_layout.py, the layout itself by validate_layout (InputError -> ValueError).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "homap/homology.h"
#include "homap/layout.h"
#include "homap/report.h"
#include "homap/result_format.h"

namespace py = pybind11;
using namespace homap;

namespace {

using VertexLoops = std::vector<std::vector<Index>>;
using VectorXi = Eigen::Matrix<Index, Eigen::Dynamic, 1>;

py::dict side_dict(const LayoutSide& s) {
  py::dict d;
  d["V"] = s.mesh.surface.V();
  d["F"] = s.mesh.surface.F();
  VectorXi original_face(Index(s.mesh.original_face.size()));
  for (std::size_t f = 0; f < s.mesh.original_face.size(); ++f) original_face[Index(f)] = s.mesh.original_face[f];
  d["original_face"] = original_face;
  d["nodes"] = s.nodes;
  d["paths"] = s.paths;
  d["rotation"] = s.rotation;
  d["cycle_classes"] = s.cycle_classes;
  d["vertices_added"] = s.vertices_added();
  return d;
}

}  // namespace

void bind_layout(py::module_& m) {
  m.def(
      "layout",
      [](const Surface& a, const VertexLoops& basis_a, const Surface& b, const VertexLoops& basis_b,
         const MatrixXi& homology_map, const std::vector<Index>& nodes, const std::vector<std::pair<int, int>>& edges,
         const VertexLoops& paths, const std::vector<Index>& nodes_b, const std::vector<Index>& image_faces,
         const std::vector<std::pair<double, double>>& image_uv, bool constrained,
         const std::optional<std::string>& report, const std::string& result_json) {
        Layout layout;
        layout.source = "layout";
        layout.nodes = nodes;
        for (std::size_t k = 0; k < edges.size(); ++k)
          layout.edges.push_back({edges[k].first, edges[k].second, k < paths.size() ? paths[k] : std::vector<Index>{}, 0});
        LayoutOptions options;
        options.homology_constraint = constrained;
        options.node_vertices_b = nodes_b;
        for (std::size_t i = 0; i < image_faces.size(); ++i)
          options.node_points_b.push_back({image_faces[i], image_uv[i].first, image_uv[i].second});
        const LayoutTransfer t = [&] {
          py::gil_scoped_release release;
          return layout_transfer(a, basis_from_vertex_loops(a, basis_a), b, basis_from_vertex_loops(b, basis_b),
                                 homology_map, layout, options);
        }();
        py::dict out;
        out["a"] = side_dict(t.a);
        out["b"] = side_dict(t.b);
        out["tree_edges"] = t.tree_edges;
        out["cycle_edges"] = t.cycle_edges;
        out["cycles"] = t.cycles;
        out["classes_match"] = t.classes_match;
        out["seconds"] = t.seconds;
        const nlohmann::json summary = layout_summary(t, layout.source);
        if (report)
          write_report_html(*report,
                            layout_report(parse_result(parse_json(result_json, "result"), "result", a, b), a, b, t, summary));
        out["summary"] = summary.dump();
        return out;
      },
      py::arg("a"), py::arg("basis_a"), py::arg("b"), py::arg("basis_b"), py::arg("homology_map"), py::arg("nodes"),
      py::arg("edges"), py::arg("paths"), py::arg("nodes_b"), py::arg("image_faces"), py::arg("image_uv"),
      py::arg("homology_constraint"), py::arg("report"), py::arg("result_json"));
}
