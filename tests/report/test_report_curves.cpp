// Curve sets, the checker texture and panel sections in the HTML report (docs/report.md "Curves and textures"),
// the checker formula, and the report of a homeomorphism: cut loops on both sides in matching colors, roots
// marked, B's texture coordinates = the positions of its vertices' images on A.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/homeomorphism.h"
#include "homap/report.h"
#include "homap/result_format.h"
#include "report/report_html.h"
#include "test_meshes.h"

namespace homap {
namespace {

using nlohmann::json;
using test::blob;
using test::expect_input_error;
using test::html_of;
using test::report_meta;

constexpr int kNu = 20, kNv = 10;
constexpr double kR = 2.0, kTube = 0.7;

json identity_result() { return test::torus_identity_result(kNu, kNv); }

struct Fixture {
  Surface a = test::grid_torus(kNu, kNv, kR, kTube);
  Surface b = test::grid_torus(kNu, kNv, 3.0, 0.5);
  ReportInputs inputs() const {
    ReportInputs in;
    in.a = &a;
    in.b = &b;
    in.result = identity_result();
    return in;
  }
  /// On A: a closed curve through face centres around the tube at i = 3, and an open one of two points;
  /// colors 7 and 2. On B: one closed curve (vertex points), color 7. Marks: two on A, none on B.
  ReportCurves curves() const {
    ReportCurves c;
    c.name = "test curves";
    std::vector<SurfacePoint> tube, pair, on_b;
    for (int j = 0; j < kNv; ++j) tube.push_back({Index(2 * (3 * kNv + j)), 1.0 / 3, 1.0 / 3});
    pair = {{0, 0, 0}, {5, 0.5, 0.5}};
    for (int j = 0; j < kNv; ++j) on_b.push_back(vertex_point(b, j));
    c.a.curves = {tube, pair};
    c.a.colors = {7, 2};
    c.a.marks = {{0, 0, 0}, {9, 0.2, 0.3}};
    c.b.curves = {on_b};
    c.b.colors = {7};
    c.closed = false;  // the two-point curve is open
    return c;
  }
};

TEST(ReportCurves, CurvesAreBlobsOfPointsAndNormals) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  in.curves.push_back(fx.curves());
  in.cycles_visible = false;
  in.sections.emplace_back("Homeomorphism", json{{"root_a", 3}});
  const std::string html = html_of(in);
  const json meta = report_meta(html);
  ASSERT_EQ(meta["curves"].size(), 1u);
  const json& set = meta["curves"][0];
  EXPECT_EQ(set["name"], "test curves");
  EXPECT_EQ(set["closed"], false);
  EXPECT_EQ(set["a"]["lengths"], json({kNv, 2}));
  EXPECT_EQ(set["a"]["colors"], json({7, 2}));
  EXPECT_EQ(set["b"]["colors"], json({7}));
  EXPECT_EQ(set["a"]["mark_count"], 2);
  EXPECT_EQ(set["b"]["mark_count"], 0);
  EXPECT_TRUE(set["b"]["marks"].is_null());
  // Points are the surface points' positions; normals the unit interpolated vertex normals, which on a torus of
  // revolution point away from the tube's core circle.
  const auto points = blob<float>(html, set["a"]["points"]), normals = blob<float>(html, set["a"]["normals"]);
  ASSERT_EQ(points.size(), 3u * (kNv + 2));
  const ReportCurves& c = in.curves[0];
  for (std::size_t i = 0; i < std::size_t(kNv); ++i) {
    const Eigen::Vector3d p = point_position(fx.a, c.a.curves[0][i]);
    const Eigen::Vector3d got(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    const Eigen::Vector3d n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    EXPECT_LT((got - p).norm(), 1e-6);
    EXPECT_NEAR(n.norm(), 1, 1e-5);
    const Eigen::Vector3d core = kR * Eigen::Vector3d(p.x(), p.y(), 0).normalized();
    EXPECT_GT(n.dot((p - core).normalized()), 0.95) << "point " << i;
  }
  const auto marks = blob<float>(html, set["a"]["marks"]);
  const Eigen::Vector3d m1 = point_position(fx.a, c.a.marks[1]);
  EXPECT_LT((Eigen::Vector3d(marks[3], marks[4], marks[5]) - m1).norm(), 1e-6);
  // The palette grows to the largest color used (8 entries for color 7), so curve colors are defined.
  ASSERT_EQ(meta["palette"].size(), 8u);
  const auto c7 = cycle_color(7);
  EXPECT_EQ(meta["palette"][7], json({c7[0], c7[1], c7[2]}));
  EXPECT_EQ(meta["cycles_visible"], false);
  EXPECT_EQ(meta["sections"], json::parse(R"([{"title": "Homeomorphism", "values": {"root_a": 3}}])"));
  EXPECT_FALSE(meta.contains("texture"));
}

TEST(ReportCurves, CheckerColorFormula) {
  CheckerPattern p;
  p.low = Eigen::Vector3d(0, 0, 0);
  p.high = Eigen::Vector3d(2, 4, 0);  // flat in z: t_z = 0.5
  p.cell = 0.5;
  auto expect = [&](const Eigen::Vector3d& x, bool odd, const Eigen::Vector3d& t) {
    const auto c = checker_color(p, x);
    for (int k = 0; k < 3; ++k) {
      const long even = std::lround(255 * (0.25 + 0.7 * t[k]));
      EXPECT_EQ(int(c[k]), odd ? std::lround(0.45 * double(even)) : even) << "at " << x.transpose() << " channel " << k;
    }
  };
  expect({0.25, 0.25, 0}, false, {0.125, 0.0625, 0.5});
  expect({0.75, 0.25, 0}, true, {0.375, 0.0625, 0.5});   // one cell over in x
  expect({0.75, 0.75, 0}, false, {0.375, 0.1875, 0.5});  // and one in y
  expect({0.25, 0.25, -0.25}, true, {0.125, 0.0625, 0.5});  // the cell below in z: parity of -1 is odd
  expect({5, -1, 0}, false, {1, 0, 0.5});  // outside the box: the ramp clamps, the cells go on (10 - 2 = 8)
  const CheckerPattern fitted = checker_pattern(test::grid_torus(kNu, kNv, kR, kTube).V(), 12);
  EXPECT_NEAR(fitted.cell, 2 * (kR + kTube) / 12, 1e-9);  // the x (and y) extent of the grid torus
  EXPECT_NEAR(fitted.high.z() - fitted.low.z(), 2 * kTube * std::sin(2 * M_PI * 2 / kNv), 1e-9);
  EXPECT_THROW(checker_pattern(MatrixX3d(0, 3)), InputError);
  EXPECT_THROW(checker_pattern(fitted.low.transpose(), 0), InputError);
}

TEST(ReportCurves, TextureCoordinatesAreABlobPerSide) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  in.texture.name = "checker";
  in.texture.pattern = checker_pattern(fx.a.V(), 6);
  in.texture.coords_a = fx.a.V();
  in.texture.coords_b = 0.5 * fx.b.V();
  const std::string html = html_of(in);
  const json meta = report_meta(html);
  const json& t = meta["texture"];
  EXPECT_EQ(t["kind"], "checker");
  EXPECT_EQ(t["cell"].get<double>(), in.texture.pattern.cell);
  EXPECT_EQ(t["low"][2].get<double>(), in.texture.pattern.low.z());
  const auto b = blob<float>(html, t["b"]);
  ASSERT_EQ(b.size(), 3u * std::size_t(fx.b.num_vertices()));
  for (Index v = 0; v < fx.b.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(b[3 * std::size_t(v) + c], float(0.5 * fx.b.V()(v, c)));
  in.texture.coords_b.resize(0, 3);  // on A only
  EXPECT_TRUE(report_meta(html_of(in))["texture"]["b"].is_null());
}

TEST(ReportCurves, BadCurvesTexturesAndSections) {
  Fixture fx;
  auto with = [&](auto change) {
    ReportInputs in = fx.inputs();
    in.curves.push_back(fx.curves());
    in.texture = {"checker", checker_pattern(fx.a.V()), fx.a.V(), fx.b.V()};
    in.sections.emplace_back("extra", json{{"k", 1}});
    change(in);
    return in;
  };
  EXPECT_NO_THROW(html_of(with([](ReportInputs&) {})));
  expect_input_error(with([](ReportInputs& in) { in.curves[0].name.clear(); }), "curve set 0 has no name");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].a = in.curves[0].b = {}; }), "on neither side");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].a.colors = {1}; }), "on A: 1 colors for 2 curves");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].b.colors = {-1}; }), "curve 0 has color -1");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].a.curves[1].resize(1); }),
                     "curve 1 has 1 points, an open curve needs at least 2");
  expect_input_error(with([](ReportInputs& in) {
                       in.curves[0].closed = true;
                       in.curves[0].a.curves[1].resize(2);
                     }),
                     "a closed curve needs at least 3");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].b.curves[0][4].face = 400; }),
                     "(test curves) on B: curve 0 point 4: face 400 out of range (grid_torus has 400 faces)");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].a.curves[0][2].u = 1.5; }),
                     "curve 0 point 2: barycentric coordinates (1.5, 0.3333333333333333) lie outside face 64");
  expect_input_error(with([](ReportInputs& in) { in.curves[0].a.marks[1].v = NAN; }), "on A: mark 1");
  expect_input_error(with([](ReportInputs& in) { in.texture.name.clear(); }), "coordinates but no name");
  expect_input_error(with([](ReportInputs& in) { in.texture.pattern.cell = 0; }), "finite cell > 0 (got 0)");
  expect_input_error(with([](ReportInputs& in) { in.texture.pattern.high.x() = -100; }), "high >= low");
  expect_input_error(with([](ReportInputs& in) { in.texture.coords_a.resize(0, 3), in.texture.coords_b.resize(0, 3); }),
                     "coordinates on neither side");
  expect_input_error(with([](ReportInputs& in) { in.texture.coords_b.conservativeResize(3, 3); }),
                     "3 coordinates on B but grid_torus has 200 vertices");
  expect_input_error(with([](ReportInputs& in) { in.texture.coords_a(11, 0) = INFINITY; }), "vertex 11 on A is not finite");
  expect_input_error(with([](ReportInputs& in) { in.sections[0].first.clear(); }), "section has no title");
  expect_input_error(with([](ReportInputs& in) { in.sections[0].second = json::array(); }), "extra is not a JSON object");
}

TEST(ReportCurves, HomeomorphismReportShowsTheCutLoopsAndTheCarriedChecker) {
  GenerateOptions o;
  o.genus = 2;
  o.target_vertices = 1200;
  const Surface a = generate_surface(o);
  const Surface b = test::deformed(a);
  const HomologyBasis ba = tree_cotree_basis(a);
  std::vector<std::vector<Index>> loops;
  for (const Loop& l : ba.loops) loops.push_back(loop_vertices(a, l));
  const HomologyBasis bb = basis_from_vertex_loops(b, loops);
  const MatrixXi id = MatrixXi::Identity(4, 4);
  const Homeomorphism h = homeomorphism(a, ba, b, bb, id);
  const json doc = {{"genus", 2},
                    {"homology_map", {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}},
                    {"basis_a", loops},
                    {"basis_b", loops}};
  const StoredResult result = parse_result(doc, "result.json", a, b);
  const ReportInputs in = homeomorphism_report(result, a, b, h, json{{"root_a", h.cut.a.root}});
  const std::string html = html_of(in);
  const json meta = report_meta(html);
  ASSERT_EQ(meta["curves"].size(), 1u);
  for (const auto& [side, system] : {std::pair{"a", &h.cut.a}, std::pair{"b", &h.cut.b}}) {
    SCOPED_TRACE(side);
    const json& s = meta["curves"][0][side];
    EXPECT_EQ(s["colors"], json({0, 1, 2, 3})) << "loop k has color k on both sides";
    ASSERT_EQ(s["lengths"].size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(s["lengths"][k], system->loops[k].size());
    // Every point is its refined loop vertex's position (refined vertices lie on the original surface).
    const auto points = blob<float>(html, s["points"]);
    const Surface& refined = system->mesh.surface;
    std::size_t i = 0;
    for (const auto& loop : system->loops)
      for (Index v : loop) {
        ASSERT_LT((Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]) - refined.position(v)).norm(),
                  1e-5 * a.bounding_box_diagonal());
        ++i;
      }
    const auto marks = blob<float>(html, s["marks"]);
    ASSERT_EQ(marks.size(), 3u);
    EXPECT_LT((Eigen::Vector3d(marks[0], marks[1], marks[2]) - refined.position(system->root)).norm(),
              1e-5 * a.bounding_box_diagonal());
  }
  EXPECT_EQ(meta["cycles_visible"], false);
  EXPECT_EQ(meta["sections"][0]["values"]["root_a"], h.cut.a.root);
  // The texture: A's positions on A; on B the position of each vertex's image on A.
  const auto tb = blob<float>(html, meta["texture"]["b"]);
  for (Index v = 0; v < b.num_vertices(); ++v) {
    const Eigen::Vector3d image = point_position(a, h.b_to_a[v]);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(tb[3 * std::size_t(v) + c], float(image[c]));
  }
  // The refined meshes' checker colors: A's by position, B's by image; B's original vertices as in the report.
  const CheckerPattern pattern = checker_pattern(a.V());
  EXPECT_EQ(meta["texture"]["cell"].get<double>(), pattern.cell);
  const auto colors_a = homeomorphism_checker_colors(a, h, true), colors_b = homeomorphism_checker_colors(a, h, false);
  ASSERT_EQ(Index(colors_a.size()), h.cut.a.mesh.surface.num_vertices());
  ASSERT_EQ(Index(colors_b.size()), h.cut.b.mesh.surface.num_vertices());
  for (Index v = 0; v < h.cut.a.mesh.surface.num_vertices(); ++v)
    ASSERT_EQ(colors_a[std::size_t(v)], checker_color(pattern, h.cut.a.mesh.surface.position(v)));
  for (Index v = 0; v < b.num_vertices(); ++v)
    ASSERT_EQ(colors_b[std::size_t(v)], checker_color(pattern, point_position(a, h.b_to_a[v])));
  // Both colors occur (the checker is not constant), on B too.
  std::set<std::array<unsigned char, 3>> distinct(colors_b.begin(), colors_b.end());
  EXPECT_GT(distinct.size(), 100u);
}

}  // namespace
}  // namespace homap
