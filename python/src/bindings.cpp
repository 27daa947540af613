// The pybind11 extension `homap._homap`: a thin layer over the C++ library. The pure-Python package checks
// what only it can name (argument types, array shapes and index ranges, before any copy into C++); the rest is
// validated here by the library. Arrays are converted (numpy <-> Eigen) and C++ errors are translated
// (InputError -> ValueError, NumericalError -> RuntimeError, both with the C++ message).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "homap/degrade.h"
#include "homap/error.h"
#include "homap/generate.h"
#include "homap/harmonic.h"
#include "homap/homeomorphism.h"
#include "homap/homology.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/map_source.h"
#include "homap/maps.h"
#include "homap/matching.h"
#include "homap/operators.h"
#include "homap/paths.h"
#include "homap/report.h"
#include "homap/result_format.h"
#include "homap/testing.h"

namespace py = pybind11;
using namespace homap;

void bind_fields(py::module_& m);  // bindings_fields.cpp
void bind_layout(py::module_& m);  // bindings_layout.cpp

namespace {

using VectorXi = Eigen::Matrix<Index, Eigen::Dynamic, 1>;
using MatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using VertexLoops = std::vector<std::vector<Index>>;

std::vector<SurfacePoint> surface_points(const VectorXi& face, const MatrixX2d& uv) {
  if (face.size() != uv.rows()) throw InputError("surface points: face and uv arrays differ in length");
  std::vector<SurfacePoint> points(size_t(face.size()));
  for (Index i = 0; i < face.size(); ++i) points[size_t(i)] = {face[i], uv(i, 0), uv(i, 1)};
  return points;
}

// smoothness None: chosen per map by cross-validation (point maps; operator maps fill with the default weight).
TransportOptions transport_options(std::optional<double> smoothness) {
  TransportOptions options;
  options.automatic_smoothness = !smoothness;
  if (smoothness) options.smoothness_weight = *smoothness;
  return options;
}

// (face (k,), barycentric weights (k, 3)) of surface points.
py::tuple point_arrays(const std::vector<SurfacePoint>& points) {
  VectorXi face(Index(points.size()));
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> bary(Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) {
    face[Index(i)] = points[i].face;
    bary.row(Index(i)) << 1 - points[i].u - points[i].v, points[i].u, points[i].v;
  }
  return py::make_tuple(face, bary);
}

VertexLoops vertex_loops(const Surface& s, const HomologyBasis& basis) {
  VertexLoops loops;
  for (const Loop& loop : basis.loops) loops.push_back(loop_vertices(s, loop));
  return loops;
}

// JSON data as Python objects (the formats nest at most 64 levels: parse_json refuses deeper).
py::object to_python(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<long long>());
    case T::number_unsigned: return py::int_(j.get<unsigned long long>());
    case T::number_float: return py::float_(j.get<double>());
    case T::string: return py::str(j.get<std::string>());
    case T::array: {
      py::list out;
      for (const auto& x : j) out.append(to_python(x));
      return out;
    }
    case T::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    default: return py::none();  // null (binary and discarded values do not occur in parsed text)
  }
}

HomologyBasis basis_of(const Surface& s, const std::optional<VertexLoops>& loops, Index root) {
  if (loops) return basis_from_vertex_loops(s, *loops);
  return tree_cotree_basis(s, {root});
}

}  // namespace

PYBIND11_MODULE(_homap, m) {
  m.doc() = "homap C++ core (use the `homap` package, which validates inputs, instead of this module)";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  // ---- Surfaces and I/O ---------------------------------------------------------------------------------
  py::class_<Surface>(m, "Surface")
      .def(py::init<MatrixX3d, MatrixX3i, std::string>(), py::arg("V"), py::arg("F"), py::arg("source") = "")
      .def_property_readonly("V", &Surface::V)
      .def_property_readonly("F", &Surface::F)
      .def_property_readonly("E", &Surface::E)
      .def_property_readonly("source", &Surface::source)
      .def_property_readonly("genus", &Surface::genus)
      .def_property_readonly("num_vertices", &Surface::num_vertices)
      .def_property_readonly("num_faces", &Surface::num_faces)
      .def_property_readonly("num_edges", &Surface::num_edges);

  m.def("read_surface", &read_surface);
  m.def("check_output_path", &check_output_path, py::arg("path"), py::arg("inputs") = std::vector<std::string>{});
  m.def("write_mesh", &write_mesh, py::arg("path"), py::arg("V"), py::arg("F"), py::arg("binary_ply") = true);
  m.def("generate_surface", [](int genus, Index vertices, const std::string& family) {
    GenerateOptions options;
    options.genus = genus;
    options.target_vertices = vertices;
    options.family = family == "plate" ? SurfaceFamily::PerforatedPlate : SurfaceFamily::RingChain;
    return generate_surface(options);
  });

  // ---- Operators --------------------------------------------------------------------------------------------
  m.def("cotan_laplacian", &cotan_laplacian);
  m.def("lumped_mass", &lumped_mass);
  m.def("laplacian_eigenbasis", [](const Surface& s, Index k) {
    Eigen::VectorXd eigenvalues;
    Eigen::MatrixXd phi = laplacian_eigenbasis(s, k, &eigenvalues);
    return py::make_tuple(std::move(eigenvalues), std::move(phi));
  });

  // ---- Homology and harmonic bases ----------------------------------------------------------------------------
  m.def("homology_basis", [](const Surface& s, std::optional<VertexLoops> loops, Index root) {
    const HomologyBasis basis = basis_of(s, loops, root);
    return py::make_tuple(vertex_loops(s, basis), basis.intersection_form, basis.root);
  });
  m.def("harmonic_basis", [](const Surface& s, const VertexLoops& loops) {
    const HarmonicBasis h = harmonic_basis(s, basis_from_vertex_loops(s, loops));
    py::dict residuals;
    residuals["closedness"] = h.closedness_residual;
    residuals["coclosedness"] = h.coclosedness_residual;
    residuals["duality"] = h.duality_residual;
    return py::make_tuple(h.forms, residuals);
  });
  m.def("homology_coordinates", [](const Surface& s, const VertexLoops& basis_loops, const std::vector<Index>& c) {
    return homology_coordinates(s, basis_from_vertex_loops(s, basis_loops), loop_from_vertices(s, c));
  });
  m.def(
      "shortest_loop_in_class",
      [](const Surface& s, const VertexLoops& basis_loops, const Eigen::VectorXi& h, Index through, int max_starts,
         std::size_t max_states) {
        const HomologyBasis basis = basis_from_vertex_loops(s, basis_loops);
        LoopSearchOptions options;
        options.max_starts = max_starts;
        options.max_states = max_states;
        const Loop loop = shortest_loop_in_class(s, basis, h, through, options);
        return loop_vertices(s, loop);
      },
      py::call_guard<py::gil_scoped_release>());
  m.def(
      "transfer_loops",
      [](const Surface& a, const VertexLoops& basis_a, const Surface& b, const VertexLoops& basis_b,
         const MatrixXi& homology_map, const VertexLoops& loops_on_a, int max_starts, std::size_t max_states) {
        std::vector<Loop> loops;
        for (const auto& l : loops_on_a) loops.push_back(loop_from_vertices(a, l));
        LoopSearchOptions options;
        options.max_starts = max_starts;
        options.max_states = max_states;
        const std::vector<Loop> images = transfer_loops(a, basis_from_vertex_loops(a, basis_a), b,
                                                        basis_from_vertex_loops(b, basis_b), homology_map, loops,
                                                        options);
        VertexLoops out;
        for (const Loop& l : images) out.push_back(loop_vertices(b, l));
        return out;
      },
      py::call_guard<py::gil_scoped_release>());

  m.def("checker_colors", [](const MatrixX3d& reference, const MatrixX3d& points, int cells) {
    const CheckerPattern pattern = checker_pattern(reference, cells);
    Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3, Eigen::RowMajor> rgb(points.rows(), 3);
    for (Index i = 0; i < points.rows(); ++i) {
      const auto c = checker_color(pattern, points.row(i).transpose());
      rgb.row(i) << c[0], c[1], c[2];
    }
    return rgb;
  });

  m.def(
      "homeomorphism",
      [](const Surface& a, const VertexLoops& basis_a, const Surface& b, const VertexLoops& basis_b,
         const MatrixXi& homology_map, Index root_a, Index root_b, bool constrained, int smooth, int pull,
         const std::optional<std::pair<VectorXi, MatrixX3d>>& targets, const std::optional<std::string>& report,
         const std::string& result_json) {
        HomeomorphismOptions options;
        options.smoothing = smooth;
        options.pull_rounds = pull;
        if (targets)
          for (Index i = 0; i < targets->first.size(); ++i)
            options.targets.push_back(
                SurfacePoint{targets->first[i], targets->second(i, 1), targets->second(i, 2)});
        options.cut.root_a = root_a;
        options.cut.root_b = root_b;
        options.cut.homology_constraint = constrained;
        Homeomorphism h = [&] {
          py::gil_scoped_release release;
          return homeomorphism(a, basis_from_vertex_loops(a, basis_a), b, basis_from_vertex_loops(b, basis_b),
                               homology_map, options);
        }();
        auto points = [](const std::vector<SurfacePoint>& p) {
          VectorXi face(Index(p.size()));
          MatrixX3d bary(Index(p.size()), 3);
          for (std::size_t i = 0; i < p.size(); ++i)
            face[Index(i)] = p[i].face, bary.row(Index(i)) << 1 - p[i].u - p[i].v, p[i].u, p[i].v;
          return py::make_tuple(face, bary);
        };
        auto side = [](const LoopSystem& s, const DiskEmbedding& e) {
          py::dict d;
          d["V"] = s.mesh.surface.V();
          d["F"] = s.mesh.surface.F();
          d["root"] = s.root;
          d["loops"] = s.loops;
          d["classes"] = s.classes;
          d["rotation"] = s.rotation;
          d["boundary_word"] = s.boundary_word;
          d["vertices_added"] = s.vertices_added();
          VectorXi original_face(Index(s.mesh.original_face.size()));
          for (std::size_t f = 0; f < s.mesh.original_face.size(); ++f) original_face[Index(f)] = s.mesh.original_face[f];
          d["original_face"] = original_face;
          VectorXi disk_vertex(Index(e.disk.vertex.size()));
          for (std::size_t i = 0; i < e.disk.vertex.size(); ++i) disk_vertex[Index(i)] = e.disk.vertex[i];
          MatrixX3i disk_faces(Index(e.disk.faces.size()), 3);
          for (std::size_t f = 0; f < e.disk.faces.size(); ++f)
            for (int k = 0; k < 3; ++k) disk_faces(Index(f), k) = e.disk.faces[f][k];
          d["disk_vertex"] = disk_vertex;
          d["disk_faces"] = disk_faces;
          d["disk_uv"] = e.uv;
          d["min_area_ratio"] = e.min_area_ratio;
          d["stretch"] = embedding_stretch(s.mesh.surface, e);
          return d;
        };
        py::dict out;
        out["a_to_b"] = points(h.a_to_b);
        out["b_to_a"] = points(h.b_to_a);
        out["a"] = side(h.cut.a, h.embedding_a);
        out["b"] = side(h.cut.b, h.embedding_b);
        out["classes_match"] = h.cut.classes_match;
        out["smoothing_iterations"] = py::make_tuple(h.smoothing_a.iterations, h.smoothing_b.iterations);
        out["pull_steps"] = h.pull.steps;
        out["pull_residual"] = py::make_tuple(h.pull.residual_before, h.pull.residual_after);
        out["seconds"] = py::make_tuple(h.cut_seconds, h.embed_seconds, h.locate_seconds);
        const nlohmann::json summary = homeomorphism_summary(h, b, options.targets);
        if (report)
          write_report_html(*report, homeomorphism_report(parse_result(parse_json(result_json, "result"), "result", a, b),
                                                          a, b, h, summary));
        out["summary"] = summary.dump();
        return out;
      });

  // ---- Input maps (each keeps both surfaces alive) --------------------------------------------------------------
  py::class_<InputMap>(m, "InputMap");
  const auto keep_surfaces = py::keep_alive<0, 1>();
  const auto keep_b = py::keep_alive<0, 2>();
  m.def(
      "vertex_points",
      [](const Surface& s, const VectorXi& vertices) {
        VectorXi face(vertices.size());
        MatrixX2d uv(vertices.size(), 2);
        for (Index i = 0; i < vertices.size(); ++i) {
          const SurfacePoint p = vertex_point(s, vertices[i]);
          face[i] = p.face, uv(i, 0) = p.u, uv(i, 1) = p.v;
        }
        return py::make_tuple(face, uv);
      },
      "Surface points (face, uv) of vertices: a corner of one incident face, as the C++ readers use.");
  m.def(
      "clamp_barycentric",
      [](MatrixX2d uv) {
        Index clamped = 0;
        for (Index i = 0; i < uv.rows(); ++i) {
          const auto c = clamp_barycentric(uv(i, 0), uv(i, 1));
          if (!c)
            throw InputError("point " + std::to_string(i) + ": barycentric coordinates are outside the triangle by "
                             "more than 1e-3");
          clamped += *c;
        }
        return py::make_tuple(uv, clamped);
      },
      "Clamps (u, v) rows within 1e-3 of the triangle into it; returns (uv, number clamped).");
  m.def(
      "correspondence_map",
      [](const Surface& a, const Surface& b, const VectorXi& face_a, const MatrixX2d& uv_a, const VectorXi& face_b,
         const MatrixX2d& uv_b, const std::string& kind, Index clamped, std::optional<double> smoothness) {
        Correspondences pairs{surface_points(face_a, uv_a), surface_points(face_b, uv_b)};
        return make_correspondence_map(a, b, std::move(pairs), kind, clamped, transport_options(smoothness));
      },
      keep_surfaces, keep_b);
  py::class_<MapSource>(m, "MapSource")
      .def(py::init<>())
      .def_readwrite("vtpm", &MapSource::vtpm)
      .def_readwrite("v2v", &MapSource::v2v)
      .def_readwrite("p2p_21", &MapSource::p2p_21)
      .def_readwrite("samples", &MapSource::samples)
      .def_readwrite("softmap", &MapSource::softmap)
      .def_readwrite("landmark_pairs", &MapSource::landmark_pairs)
      .def_readwrite("landmarks", &MapSource::landmarks)
      .def_readwrite("project", &MapSource::project)
      .def_readwrite("softmap_transposed", &MapSource::softmap_transposed)
      .def_readwrite("align_landmarks", &MapSource::align_landmarks)
      .def_readwrite("align_scale", &MapSource::align_scale)
      .def_readwrite("align_rigid", &MapSource::align_rigid);
  m.def(
      "input_map",
      [](const Surface& a, const Surface& b, const MapSource& source, std::optional<double> smoothness) {
        return make_input_map(source, a, b, transport_options(smoothness));
      },
      keep_surfaces, keep_b, "The map a file source describes (map_source.h), as `homap infer` builds it.");
  m.def(
      "functional_map",
      [](const Surface& a, const Surface& b, Eigen::MatrixXd C, Eigen::MatrixXd phi_a, Eigen::MatrixXd phi_b,
         bool transposed, std::optional<double> smoothness) {
        FunctionalMapOptions options;
        options.transposed = transposed;
        options.transport = transport_options(smoothness);
        return make_functional_map(a, b, std::move(C), std::move(phi_a), std::move(phi_b), options);
      },
      keep_surfaces, keep_b);
  m.def(
      "degrade",
      [](const Surface& a, const Surface& b, const InputMap& map, Index samples, std::optional<Index> keep,
         double outliers, double noise, unsigned long long seed) {
        const Correspondences* dense = map.correspondences();
        if (!dense) throw InputError("degrade: the map has no point correspondences to degrade");
        DegradeOptions o;
        o.samples = samples;
        o.keep = keep;
        o.outliers = outliers;
        o.noise = noise;
        o.seed = seed;
        const Correspondences out = degrade_correspondences(a, b, *dense, o);
        const py::tuple pa = point_arrays(out.on_a), pb = point_arrays(out.on_b);
        return py::make_tuple(pa[0], pa[1], pb[0], pb[1]);
      },
      "Degraded samples (face_a, bary_a, face_b, bary_b) of a point map: draw, keep, permute, displace.");
  m.def("read_dense_matrix", &read_dense_matrix);
  m.def(
      "soft_map",
      [](const Surface& a, const Surface& b, const VectorXi& rows, const VectorXi& cols, const Eigen::VectorXd& values,
         Index n_rows, Index n_cols, bool transposed, std::optional<double> smoothness) {
        if (rows.size() != cols.size() || rows.size() != values.size())
          throw InputError("soft map: rows, cols and values differ in length");
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(size_t(values.size()));
        for (Index t = 0; t < values.size(); ++t) triplets.emplace_back(rows[t], cols[t], values[t]);
        SparseMatrix W(n_rows, n_cols);
        W.setFromTriplets(triplets.begin(), triplets.end());
        SoftMapOptions options;
        options.transposed = transposed;
        options.transport = transport_options(smoothness);
        return make_soft_map(a, b, std::move(W), options, "softmap");
      },
      keep_surfaces, keep_b);
  m.def(
      "projection_map",
      [](const Surface& a, const Surface& b, std::optional<std::pair<VectorXi, VectorXi>> landmark_vertices,
         std::optional<bool> with_scale, std::optional<double> smoothness) {
        ProjectionOptions options;
        options.scale = !with_scale ? AlignScale::Auto : *with_scale ? AlignScale::Similarity : AlignScale::Rigid;
        options.transport = transport_options(smoothness);
        if (landmark_vertices) {
          Correspondences pairs;
          for (Index i = 0; i < landmark_vertices->first.size(); ++i) {
            pairs.on_a.push_back(vertex_point(a, landmark_vertices->first[i]));
            pairs.on_b.push_back(vertex_point(b, landmark_vertices->second[i]));
          }
          options.align_with = std::move(pairs);
        }
        return projection_map(a, b, options);
      },
      keep_surfaces, keep_b);

  // ---- The whole method ----------------------------------------------------------------------------------------
  m.def(
      "infer_json",
      [](const Surface& a, const Surface& b, const InputMap& map, Index root_a, Index root_b,
         std::optional<VertexLoops> loops_a, std::optional<VertexLoops> loops_b, const std::string& objective,
         const std::string& metric, const std::string& orientation, double time_limit, int threads,
         double load_seconds, double map_seconds, std::optional<std::string> report,
         std::optional<bool> modulus_weights) {
        const auto t0 = std::chrono::steady_clock::now();
        InferOptions options;
        options.basis_a.root = root_a;
        options.basis_b.root = root_b;
        options.loops_a = std::move(loops_a);
        options.loops_b = std::move(loops_b);
        options.objective = parse_objective(objective);
        options.metric = parse_form_metric(metric);
        options.orientation = parse_orientation_mode(orientation);
        options.matching.time_limit = time_limit;
        options.matching.threads = threads;
        if (modulus_weights) {  // given: on at any size, or off; None: the default (on up to a size of B)
          options.modulus_weights = *modulus_weights;
          options.modulus_weights_max_size = 0;
        }
        InferResult r = infer_homology_map(a, b, map, options);
        // Same bookkeeping as `homap infer`: map construction counts as loading and as transport.
        r.timings.load = load_seconds + map_seconds;
        r.timings.transport += map_seconds;
        r.timings.total = load_seconds + map_seconds +
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (report) write_report_html(*report, inference_report(r, a, b, map, "result"));
        return result_json(r, a, b);
      },
      py::call_guard<py::gil_scoped_release>());

  m.def(
      "solve",
      [](Eigen::MatrixXd gram, Eigen::MatrixXd target, MatrixXi omega_a, MatrixXi omega_b, double time_limit,
         bool runner_up, double runner_up_gap, int threads) {
        MatchingProblem problem{std::move(gram), std::move(target), std::move(omega_a), std::move(omega_b)};
        MatchingOptions options;
        options.time_limit = time_limit;
        options.runner_up = runner_up;
        options.runner_up_gap = runner_up_gap;
        options.threads = threads;
        MatchingResult r;
        {
          py::gil_scoped_release release;
          r = solve_symplectic_matching(problem, options);
        }
        return to_python(nlohmann::json::parse(solve_json(r)));  // the fields `homap solve` writes
      },
      py::arg("gram"), py::arg("target"), py::arg("omega_a"), py::arg("omega_b"), py::arg("time_limit") = 60.0,
      py::arg("runner_up") = true, py::arg("runner_up_gap") = 4.0, py::arg("threads") = 0);
  m.attr("MAX_THREADS") = MatchingOptions::kMaxThreads;
  m.attr("BARYCENTRIC_TOLERANCE") = kBarycentricTolerance;
  m.def(
      "parse_result",
      [](const std::string& text, const std::string& source) { return to_python(parse_result_text(text, source).json); },
      "The validated result.json document (result_format.h) as Python data; ValueError naming source and key.");
  m.def(
      "benchmark_matching_instance",
      [](int genus, double sigma, int index) {
        const PlantedMatching inst = benchmark_matching_instance(genus, sigma, index);
        py::dict out;
        out["G"] = inst.problem.gram;
        out["C"] = inst.problem.target;
        out["omega_a"] = inst.problem.omega_a;
        out["omega_b"] = inst.problem.omega_b;
        out["planted"] = inst.planted;
        return out;
      },
      py::arg("genus"), py::arg("sigma"), py::arg("index"));

  bind_fields(m);
  bind_layout(m);
}
