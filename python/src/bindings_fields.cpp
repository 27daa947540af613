// Bindings of the fields stage (include/homap/fields.h) and of the class and path functions of paths.h that the
// Python package exposes with them. Registered from bindings.cpp; validation of shapes and ranges is in
// python/homap/_fields.py.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "homap/fields.h"
#include "homap/maps.h"
#include "homap/paths.h"

namespace py = pybind11;
using namespace homap;

namespace {

using VertexLoops = std::vector<std::vector<Index>>;

py::dict analysis_dict(const DirectionFieldAnalysis& r) {
  py::dict d;
  d["n"] = r.n;
  d["vertex_index"] = r.vertex_index;
  d["turning_numbers"] = r.turning_numbers;
  d["generator_turning_numbers"] = r.generator_turning_numbers;
  d["dirichlet_energy"] = r.dirichlet_energy;
  d["rotation_norm"] = r.rotation_norm;
  return d;
}

py::dict field_dict(const Surface& s, const DirectionField& f) {
  py::dict d;
  d["angles"] = f.angles;
  d["vectors"] = face_vectors_of_angles(s, f.angles);
  d["analysis"] = analysis_dict(f.analysis);
  d["connection_residual"] = f.connection_residual;
  d["unrealized"] = f.unrealized;
  d["turning_realized"] = f.turning_realized;
  return d;
}

}  // namespace

void bind_fields(py::module_& m) {
  m.def("path_from_vertices", [](const Surface& s, const std::vector<Index>& vertices, bool closed) {
    return path_from_vertices(s, vertices, closed, "loop");
  });
  m.def("integrate_along", [](const Surface& s, const Eigen::MatrixXd& forms, const Path& halfedges, bool closed) {
    check_halfedge_path(s, halfedges, closed, "halfedges");
    return Eigen::RowVectorXd(integrate_along(s, forms, halfedges));
  });
  m.def(
      "shortest_path_in_class",
      [](const Surface& s, const VertexLoops& basis_loops, Index from, Index to, const Eigen::VectorXi& h,
         std::size_t max_states) {
        LoopSearchOptions options;
        options.max_states = max_states;
        const Path path = shortest_path_in_class(s, basis_from_vertex_loops(s, basis_loops), from, to, h, options);
        std::vector<Index> vertices{from};
        for (const Index x : path) vertices.push_back(s.head(x));
        return vertices;
      },
      py::call_guard<py::gil_scoped_release>());
  m.def("relative_class", [](const Surface& s, const VertexLoops& basis_loops, const std::vector<Index>& vertices) {
    const HomologyBasis basis = basis_from_vertex_loops(s, basis_loops);
    return relative_class(s, period_cochains(s, basis), path_from_vertices(s, vertices, false, "path"));
  });
  m.def("cohomology_map", &cohomology_map);
  m.def("transfer_classes", &transfer_classes);
  m.def("transfer_cohomology_coefficients", &transfer_cohomology_coefficients);
  m.def("transfer_turning_numbers", &transfer_turning_numbers);

  m.def("harmonic_class", [](const Surface& s, const VertexLoops& basis_loops, const std::string& kind,
                             const Eigen::MatrixXd& data, double tolerance) {
    const HomologyBasis basis = basis_from_vertex_loops(s, basis_loops);
    if (kind == "form") {
      HarmonicClassOptions options;
      options.closedness_tolerance = tolerance;
      return periods_of_closed_form(s, basis, data.col(0), options);
    }
    return harmonic_coefficients_of_face_vectors(s, harmonic_basis(s, basis), MatrixX3d(data));
  });
  m.def("harmonic_field", [](const Surface& s, const VertexLoops& basis_loops, const Eigen::VectorXd& coefficients) {
    const HarmonicField f = harmonic_field(s, harmonic_basis(s, basis_from_vertex_loops(s, basis_loops)), coefficients);
    return py::make_tuple(f.form, f.vectors);
  });
  m.def("angles_of_face_vectors", [](const Surface& s, const MatrixX3d& vectors) {
    return angles_of_face_vectors(s, vectors, "vectors");
  });
  m.def("face_vectors_of_angles", &face_vectors_of_angles);
  m.def("face_frames", [](const Surface& s) {
    MatrixX3d e1, e2;
    face_frames(s, e1, e2);
    return py::make_tuple(e1, e2);
  });
  m.def("analyze_direction_field",
        [](const Surface& s, const VertexLoops& basis_loops, const Eigen::VectorXd& angles, int n) {
          return analysis_dict(analyze_direction_field(s, basis_from_vertex_loops(s, basis_loops), angles, n));
        });
  m.def("design_direction_field", [](const Surface& s, const VertexLoops& basis_loops, int n,
                                     const Eigen::VectorXi& vertex_index, const Eigen::VectorXi& turning, double angle0) {
    return field_dict(s, design_direction_field(s, basis_from_vertex_loops(s, basis_loops), n, vertex_index, turning,
                                                angle0));
  });
  m.def("transfer_direction_field", [](const Surface& a, const VertexLoops& basis_a, const Surface& b,
                                       const VertexLoops& basis_b, const MatrixXi& homology_map,
                                       const Eigen::VectorXd& angles, int n, const std::vector<Index>& vertex_image) {
    const DirectionFieldTransfer r =
        transfer_direction_field(a, basis_from_vertex_loops(a, basis_a), b, basis_from_vertex_loops(b, basis_b),
                                 homology_map, angles, n, vertex_image);
    py::dict d;
    d["on_a"] = analysis_dict(r.on_a);
    d["vertex_index_b"] = r.vertex_index_b;
    d["turning_numbers_b"] = r.turning_numbers_b;
    d["on_b"] = field_dict(b, r.on_b);
    return d;
  });
  m.def("read_vtpm_points", [](const Surface& a, const Surface& b, const std::string& path) {
    const VertexToPointMap map = read_vtpm(path, a, b);
    std::vector<Index> face;
    Eigen::MatrixX2d uv(Index(map.image.size()), 2);
    for (size_t i = 0; i < map.image.size(); ++i) {
      face.push_back(map.image[i].face);
      uv(Index(i), 0) = map.image[i].u, uv(Index(i), 1) = map.image[i].v;
    }
    return py::make_tuple(face, uv);
  });
  m.def("nearest_corners", [](const Surface& b, const std::vector<Index>& face, const Eigen::MatrixX2d& uv) {
    std::vector<Eigen::Vector2d> points(size_t(uv.rows()));
    for (Index i = 0; i < uv.rows(); ++i) points[size_t(i)] = uv.row(i).transpose();
    return nearest_corners(b, face, points);
  });
}
