// The HTML report and the viewer exports: exports parse back with homap's reader, the HTML embeds exactly the
// geometry and result it was given, and every bad input is an InputError.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/report.h"
#include "report/report_html.h"
#include "test_meshes.h"

namespace homap {
namespace {

using nlohmann::json;
using test::blob;
using test::expect_input_error;
using test::html_of;
using test::report_meta;
using test::script_content;
namespace fs = std::filesystem;

constexpr int kNu = 24, kNv = 12;

/// The grid torus' longitude (i, 0) and meridian (0, j) as closed vertex sequences.
std::vector<std::vector<Index>> torus_loops(int nu = kNu, int nv = kNv) {
  std::vector<Index> longitude, meridian;
  for (int i = 0; i < nu; ++i) longitude.push_back(i * nv);
  for (int j = 0; j < nv; ++j) meridian.push_back(j);
  return {longitude, meridian};
}

/// B: the same connectivity as A, embedded differently (so the identity is the true homology map).
Surface deformed(const Surface& a) {
  MatrixX3d V = a.V();
  for (Index v = 0; v < V.rows(); ++v) {
    const double x = V(v, 0), y = V(v, 1), z = V(v, 2);
    V.row(v) << 1.5 * x + 0.2 * y * y, 0.7 * y, z + 0.3 * std::sin(x);
  }
  return Surface(V, a.F(), "torus_b");
}

json identity_result(const std::vector<std::vector<Index>>& loops) {
  return {{"genus", 1},
          {"homology_map", {{1, 0}, {0, 1}}},
          {"cohomology_map", {{1, 0}, {0, 1}}},
          {"intersection_form_a", {{0, 1}, {-1, 0}}},
          {"intersection_form_b", {{0, 1}, {-1, 0}}},
          {"basis_a", loops},
          {"basis_b", loops},
          {"unconstrained_cohomology_map", {{0.98, 0.01}, {-0.02, 1.01}}},
          {"objective", 0.0123},
          {"lower_bound", 0.0123},
          {"status", "optimal"},
          {"runner_up", {{"cohomology_map", {{1, 1}, {0, 1}}}, {"objective", 3.5}}},
          {"map", {{"kind", "v2v"}, {"samples", 288}, {"clamped", 0}}},
          {"timings", {{"load", 0.01}, {"total", 0.1}}}};
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("homap_test_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

struct Fixture {
  Surface a = test::grid_torus(kNu, kNv);
  Surface b = deformed(a);
  ReportInputs inputs() const {
    ReportInputs in;
    in.a = &a;
    in.b = &b;
    in.result = identity_result(torus_loops());
    in.result_source = "fixture.json";
    return in;
  }
};

// ------------------------------------------------------------------------------------------------- HTML

TEST(ReportHtml, EmbedsGeometryResultAndViewer) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  for (Index v = 0; v < 10; ++v) {
    in.samples_a.push_back(fx.a.position(v * 7));
    in.samples_b.push_back(fx.b.position(v * 7));
  }
  in.potentials_a.resize(fx.a.num_vertices(), 2);
  for (Index v = 0; v < fx.a.num_vertices(); ++v) in.potentials_a.row(v) << (v / kNv) / double(kNu), (v % kNv) / double(kNv);
  in.potentials_b = in.potentials_a;
  in.potentials_b(5, 1) = std::numeric_limits<double>::quiet_NaN();  // undefined vertex allowed
  const std::string html = html_of(in);

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  const json meta = report_meta(html);
  EXPECT_EQ(meta["result"], in.result);
  EXPECT_EQ(meta["palette"].size(), 2u);
  EXPECT_EQ(meta["palette"][1], json(cycle_color(1)));
  for (const auto& [side, s] : {std::pair{"a", &fx.a}, std::pair{"b", &fx.b}}) {
    const json& m = meta[side];
    EXPECT_EQ(m["vertices"], s->num_vertices());
    EXPECT_EQ(m["faces"], s->num_faces());
    const auto positions = blob<float>(html, m["positions"]);
    ASSERT_EQ(positions.size(), size_t(3 * s->num_vertices()));
    for (Index v = 0; v < s->num_vertices(); ++v)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(positions[3 * v + c], float(s->V()(v, c))) << side << " vertex " << v;
    const auto triangles = blob<std::uint32_t>(html, m["triangles"]);
    ASSERT_EQ(triangles.size(), size_t(3 * s->num_faces()));
    for (Index f = 0; f < s->num_faces(); ++f)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(triangles[3 * f + k], std::uint32_t(s->F()(f, k)));
    const auto samples = blob<float>(html, m["samples"]);
    EXPECT_EQ(samples.size(), 30u);
    EXPECT_EQ(samples[3 * 9 + 2], float(s->V()(63, 2)));
    EXPECT_EQ(m["potential_count"], 2);
  }
  const auto phi_b = blob<float>(html, meta["b"]["potentials"]);  // column-major
  EXPECT_EQ(phi_b[fx.b.num_vertices() + 7], float(7.0 / kNv));
  EXPECT_TRUE(std::isnan(phi_b[fx.b.num_vertices() + 5]));
  EXPECT_EQ(phi_b[(kNv + 3)], float(1.0 / kNu));
  EXPECT_TRUE(meta["image_cycles_b"].is_null());
  // The viewer bundle (three.js + viewer) is inlined, and nothing is fetched at view time.
  const std::string_view viewer = report_viewer_script();
  EXPECT_GT(viewer.size(), 100000u);
  EXPECT_NE(viewer.find("homapViewer"), std::string_view::npos);
  EXPECT_NE(html.find(viewer), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST(ReportHtml, ImageCyclesAndScriptSafeText) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  in.image_cycles_b = torus_loops();
  in.result["map"]["kind"] = "</script><script>alert(1)</script>";
  in.title = "A & <B>";
  const std::string html = html_of(in);
  const json meta = report_meta(html);
  EXPECT_EQ(meta["image_cycles_b"], json(in.image_cycles_b));
  EXPECT_EQ(meta["result"]["map"]["kind"], in.result["map"]["kind"]);
  EXPECT_EQ(script_content(html, "homap-meta").find("</"), std::string::npos);
  EXPECT_NE(html.find("<title>A &amp; &lt;B&gt;</title>"), std::string::npos);
  EXPECT_TRUE(meta["a"]["samples"].is_null());
  EXPECT_TRUE(meta["a"]["potentials"].is_null());
}

TEST(ReportHtml, GenusZeroHasNoCycles) {
  // A sphere-like closed mesh: the boundary of a tetrahedron.
  MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  MatrixX3i F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  const Surface s(V, F, "tetra");
  ReportInputs in;
  in.a = in.b = &s;
  in.result = {{"genus", 0}, {"homology_map", json::array()}, {"basis_a", json::array()}, {"basis_b", json::array()}};
  const json meta = report_meta(html_of(in));
  EXPECT_EQ(meta["palette"].size(), 0u);
  EXPECT_EQ(meta["a"]["faces"], 4);
}

TEST(ReportHtml, WritesFileAtomicallyAndOnlyForValidInput) {
  Fixture fx;
  const std::string path = temp_path("report.html");
  fs::remove(path);
  ReportInputs bad = fx.inputs();
  bad.result["genus"] = 2;
  EXPECT_THROW(write_report_html(path, bad), InputError);
  EXPECT_FALSE(fs::exists(path));
  write_report_html(path, fx.inputs());
  EXPECT_EQ(slurp(path), html_of(fx.inputs()));
}

TEST(ReportHtml, LargeMeshIsCompactBinary) {
  // 1M triangles: the HTML is the base64 of 12 bytes per vertex and per face, plus the fixed viewer and JSON.
  const Surface big = test::grid_torus(1000, 500);
  ASSERT_EQ(big.num_faces(), 1000000);
  ReportInputs in;
  in.a = in.b = &big;
  in.result = identity_result(torus_loops(1000, 500));
  const std::string path = temp_path("big.html");
  write_report_html(path, in);
  const auto size = fs::file_size(path);
  auto b64 = [](size_t bytes) { return 4 * ((bytes + 2) / 3); };
  const size_t geometry = 2 * (b64(12 * size_t(big.num_vertices())) + b64(12 * size_t(big.num_faces())));
  const size_t fixed = report_viewer_script().size() + in.result.dump().size();
  EXPECT_GE(size, geometry + fixed);
  EXPECT_LE(size, geometry + fixed + 4096) << "more than geometry + viewer + result: per-vertex text?";
  fs::remove(path);
}

TEST(ReportHtml, BadInputs) {
  Fixture fx;
  const ReportInputs good = fx.inputs();
  EXPECT_NO_THROW(html_of(good));
  auto with = [&](auto change) {
    ReportInputs in = good;
    change(in);
    return in;
  };
  expect_input_error(with([](ReportInputs& in) { in.b = nullptr; }), "both surfaces");
  expect_input_error(with([](ReportInputs& in) { in.result = json::array(); }), "fixture.json: expected a JSON object");
  for (const char* key : {"genus", "homology_map", "basis_a", "basis_b"})
    expect_input_error(with([&](ReportInputs& in) { in.result.erase(key); }), std::string("'") + key + "' is missing");
  expect_input_error(with([](ReportInputs& in) { in.result["genus"] = "one"; }), "non-negative integer");
  expect_input_error(with([](ReportInputs& in) { in.result["genus"] = 2; }), "has genus 1");
  expect_input_error(with([](ReportInputs& in) { in.result["homology_map"] = {{1, 0}}; }), "2 x 2 matrix");
  expect_input_error(with([](ReportInputs& in) { in.result["homology_map"][1] = {0, 1, 2}; }), "row 1");
  expect_input_error(with([](ReportInputs& in) { in.result["homology_map"][0][1] = 0.5; }), "(0, 1) is not an integer");
  expect_input_error(with([](ReportInputs& in) { in.result["intersection_form_b"][1][0] = "x"; }), "intersection_form_b");
  expect_input_error(with([](ReportInputs& in) { in.result["unconstrained_cohomology_map"][0][0] = "x"; }),
                     "not a finite number");
  expect_input_error(with([](ReportInputs& in) { in.result["objective"] = "small"; }), "'objective': expected a number");
  expect_input_error(with([](ReportInputs& in) { in.result["status"] = 1; }), "'status'");
  expect_input_error(with([](ReportInputs& in) { in.result["runner_up"] = {{"objective", 1.0}}; }), "runner_up");
  expect_input_error(with([](ReportInputs& in) { in.result["runner_up"]["cohomology_map"] = {{1}}; }), "runner_up");
  expect_input_error(with([](ReportInputs& in) { in.result["timings"] = 3; }), "'timings'");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_a"].erase(0); }), "expected 2 loops");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_b"][1] = 3; }), "loop 1 is not a list");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_b"][1][2] = 100000; }), "loop 1 position 2");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_a"][0][3] = -1; }), "not a vertex");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_a"][0][3] = 5; }), "not adjacent");
  expect_input_error(with([](ReportInputs& in) { in.result["basis_a"][1] = {3}; }), "at least 2 vertices");
  expect_input_error(with([](ReportInputs& in) { in.image_cycles_b = {torus_loops()[0]}; }), "1 image cycles");
  expect_input_error(with([](ReportInputs& in) { in.image_cycles_b = {{0, 1, 2}, {0, 5}}; }), "not adjacent");
  expect_input_error(with([&](ReportInputs& in) {
                       in.samples_a = {fx.a.position(0)};
                       in.samples_b = {fx.b.position(0), fx.b.position(1)};
                     }),
                     "1 samples on A but 2 on B");
  expect_input_error(with([](ReportInputs& in) { in.samples_b = {Eigen::Vector3d(0, NAN, 0)}; }), "sample 0 on B");
  expect_input_error(with([](ReportInputs& in) { in.potentials_a = Eigen::MatrixXd::Zero(5, 2); }), "5 rows");
  expect_input_error(with([&](ReportInputs& in) {
                       in.potentials_a = Eigen::MatrixXd::Zero(fx.a.num_vertices(), 2);
                       in.potentials_a(7, 1) = INFINITY;
                     }),
                     "infinite at vertex 7");
  expect_input_error(with([&](ReportInputs& in) {
                       in.potentials_a = Eigen::MatrixXd::Zero(fx.a.num_vertices(), 2);
                       in.potentials_b = Eigen::MatrixXd::Zero(fx.b.num_vertices(), 1);
                     }),
                     "2 potentials on A but 1 on B");
}

// ------------------------------------------------------------------------------------------------- exports

/// Minimal reader of the `l` elements of an OBJ (homap's mesh reader ignores them).
std::vector<std::vector<long>> obj_polylines(const std::string& path) {
  std::istringstream in(slurp(path));
  std::vector<std::vector<long>> lines;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream tokens(line);
    std::string tag;
    tokens >> tag;
    if (tag != "l") continue;
    lines.emplace_back();
    long i;
    while (tokens >> i) lines.back().push_back(i);
  }
  return lines;
}

/// Header of a binary PLY: (element name, count) in order, property names per element, and the body offset.
struct PlyHeader {
  std::vector<std::pair<std::string, long>> elements;
  std::vector<std::vector<std::string>> properties;
  size_t body = 0;
};
PlyHeader ply_header(const std::string& data) {
  PlyHeader h;
  h.body = data.find("end_header\n") + std::strlen("end_header\n");
  std::istringstream in(data.substr(0, h.body));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream t(line);
    std::string tag, a, b;
    t >> tag;
    if (tag == "element") {
      long count;
      t >> a >> count;
      h.elements.emplace_back(a, count);
      h.properties.emplace_back();
    } else if (tag == "property") {
      t >> a >> b;
      if (a == "list") t >> b >> b;
      h.properties.back().push_back(b);
    }
  }
  return h;
}

template <class T>
T read_at(const std::string& data, size_t& offset) {
  T x;
  std::memcpy(&x, data.data() + offset, sizeof(T));
  offset += sizeof(T);
  return x;
}

TEST(Exports, CyclesObjParsesBack) {
  Fixture fx;
  const auto loops = torus_loops();
  const std::string path = temp_path("cycles.obj");
  write_cycles_obj(path, fx.a, loops);
  const MeshArrays m = read_mesh_arrays(path);
  ASSERT_EQ(m.V.rows(), Index(loops[0].size() + loops[1].size()));
  EXPECT_EQ(m.F.rows(), 0);
  EXPECT_NEAR((m.V.row(loops[0].size() + 5) - fx.a.V().row(loops[1][5])).norm(), 0, 1e-7);
  const auto lines = obj_polylines(path);
  ASSERT_EQ(lines.size(), loops.size());
  long first = 1;
  for (size_t j = 0; j < loops.size(); ++j) {
    ASSERT_EQ(lines[j].size(), loops[j].size() + 1) << "closed: first index repeated";
    EXPECT_EQ(lines[j].front(), first);
    EXPECT_EQ(lines[j].back(), first);
    for (size_t i = 0; i < loops[j].size(); ++i) {  // each OBJ vertex is the loop vertex it stands for
      const long obj_index = lines[j][i] - 1;
      EXPECT_NEAR((m.V.row(obj_index) - fx.a.V().row(loops[j][i])).norm(), 0, 1e-7);
    }
    first += long(loops[j].size());
  }
}

TEST(Exports, CyclesPlyParsesBack) {
  Fixture fx;
  const auto loops = torus_loops();
  const std::string path = temp_path("cycles.ply");
  write_cycles_ply(path, fx.b, loops);
  const MeshArrays m = read_mesh_arrays(path);
  const size_t total = loops[0].size() + loops[1].size();
  ASSERT_EQ(size_t(m.V.rows()), total);
  EXPECT_EQ(m.F.rows(), 0);
  const std::string data = slurp(path);
  const PlyHeader h = ply_header(data);
  ASSERT_EQ(h.elements.size(), 2u);
  EXPECT_EQ(h.elements[1], (std::pair<std::string, long>("edge", long(total))));
  EXPECT_EQ(h.properties[1], (std::vector<std::string>{"vertex1", "vertex2", "cycle", "red", "green", "blue"}));
  size_t offset = h.body + total * 12;
  ASSERT_EQ(data.size(), offset + total * 15);
  int first = 0;
  for (size_t j = 0; j < loops.size(); ++j) {
    const int n = int(loops[j].size());
    for (int i = 0; i < n; ++i) {
      const int u = read_at<std::int32_t>(data, offset), v = read_at<std::int32_t>(data, offset);
      EXPECT_EQ(read_at<std::int32_t>(data, offset), int(j));
      const auto color = cycle_color(int(j));
      for (int c = 0; c < 3; ++c) EXPECT_EQ(read_at<unsigned char>(data, offset), color[c]);
      EXPECT_EQ(u, first + i);
      EXPECT_EQ(v, first + (i + 1) % n);
      // The edge joins the positions of consecutive loop vertices, which are mesh neighbors.
      EXPECT_GE(fx.b.find_halfedge(loops[j][i], loops[j][(i + 1) % n]), 0);
      EXPECT_NEAR((m.V.row(u) - fx.b.V().row(loops[j][i])).norm(), 0, 1e-6);
    }
    first += n;
  }
}

TEST(Exports, MeshWithScalarsParsesBack) {
  Fixture fx;
  Eigen::VectorXd phi(fx.a.num_vertices()), psi(fx.a.num_vertices());
  for (Index v = 0; v < fx.a.num_vertices(); ++v) {
    phi[v] = 0.25 * v;
    psi[v] = -double(v % 7);
  }
  phi[3] = std::numeric_limits<double>::quiet_NaN();
  const std::string path = temp_path("fields.ply");
  write_mesh_with_scalars_ply(path, fx.a, {{"phi_1", phi}, {"psi", psi}});
  const MeshArrays m = read_mesh_arrays(path);
  ASSERT_EQ(m.V.rows(), fx.a.num_vertices());
  ASSERT_EQ(m.F.rows(), fx.a.num_faces());
  EXPECT_EQ(m.F, fx.a.F());
  EXPECT_LT((m.V - fx.a.V()).cwiseAbs().maxCoeff(), 1e-6);
  const Surface round_trip(m.V, m.F, path);  // still a valid closed surface of the same genus
  EXPECT_EQ(round_trip.genus(), 1);
  const std::string data = slurp(path);
  const PlyHeader h = ply_header(data);
  EXPECT_EQ(h.properties[0], (std::vector<std::string>{"x", "y", "z", "phi_1", "psi"}));
  for (Index v : {0, 3, 17, fx.a.num_vertices() - 1}) {
    size_t offset = h.body + size_t(v) * 20 + 12;
    const float p = read_at<float>(data, offset), q = read_at<float>(data, offset);
    if (v == 3) EXPECT_TRUE(std::isnan(p));
    else EXPECT_EQ(p, float(phi[v]));
    EXPECT_EQ(q, float(psi[v]));
  }
}

TEST(Exports, MeshWithColorsParsesBack) {
  Fixture fx;
  std::vector<std::array<unsigned char, 3>> colors(std::size_t(fx.b.num_vertices()));
  for (std::size_t v = 0; v < colors.size(); ++v)
    colors[v] = {(unsigned char)(v % 256), (unsigned char)(255 - v % 200), (unsigned char)(7 * v % 256)};
  const std::string path = temp_path("colors.ply");
  write_mesh_with_colors_ply(path, fx.b, colors);
  const MeshArrays m = read_mesh_arrays(path);  // homap's reader skips the color properties
  EXPECT_EQ(m.F, fx.b.F());
  EXPECT_LT((m.V - fx.b.V()).cwiseAbs().maxCoeff(), 1e-6);
  const std::string data = slurp(path);
  const PlyHeader h = ply_header(data);
  EXPECT_EQ(h.properties[0], (std::vector<std::string>{"x", "y", "z", "red", "green", "blue"}));
  ASSERT_EQ(data.size(), h.body + std::size_t(fx.b.num_vertices()) * 15 + std::size_t(fx.b.num_faces()) * 13);
  for (std::size_t v = 0; v < colors.size(); ++v) {
    size_t offset = h.body + v * 15 + 12;
    for (int c = 0; c < 3; ++c) ASSERT_EQ(read_at<unsigned char>(data, offset), colors[v][c]) << "vertex " << v;
  }
}

TEST(Exports, BadInputs) {
  Fixture fx;
  const std::string path = temp_path("bad.obj");
  fs::remove(path);
  auto expect = [&](auto call, const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "no InputError; expected '" << needle << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
  };
  expect([&] { write_cycles_obj(path, fx.a, {{0, 1, 2, 100000}}); }, "position 3: vertex 100000 out of range");
  expect([&] { write_cycles_ply(path, fx.a, {{0, 1}, {0, 50}}); }, "cycle loop 1 position 0: vertices 0 and 50 are not adjacent");
  expect([&] { write_cycles_obj(path, fx.a, {{4}}); }, "at least 2 vertices");
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(fx.a.num_vertices());
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"", ok}}); }, "empty name");
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"phi 1", ok}}); }, "[A-Za-z0-9_]");
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"y", ok}}); }, "clashes with a coordinate");
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"phi", ok}, {"phi", ok}}); }, "given twice");
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"phi", Eigen::VectorXd::Zero(4)}}); }, "has 4 values");
  Eigen::VectorXd inf = ok;
  inf[9] = -INFINITY;
  expect([&] { write_mesh_with_scalars_ply(path, fx.a, {{"phi", inf}}); }, "infinite at vertex 9");
  expect([&] { write_mesh_with_colors_ply(path, fx.a, {{1, 2, 3}}); }, "1 vertex colors but grid_torus has");
}

TEST(Exports, PaletteIsDistinct) {
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < i; ++j) EXPECT_NE(cycle_color(i), cycle_color(j)) << i << " vs " << j;
}

}  // namespace
}  // namespace homap
