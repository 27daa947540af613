// Fields in the HTML report (docs/report.md "Fields"): per-face vectors and singular vertices per side as blobs
// listed in the meta block; a report without fields carries none of the new keys; bad fields are InputErrors.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Geometry>
#include <set>
#include <sstream>

#include "homap/error.h"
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

constexpr int kNu = 20, kNv = 10;

json identity_result() { return test::torus_identity_result(kNu, kNv); }

/// Per face: its first edge rotated by `turn` radians about the face normal times a face-dependent length, so
/// every face has a different tangent vector.
MatrixX3d face_vectors(const Surface& s, double turn) {
  MatrixX3d out(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d p0 = s.position(s.F()(f, 0)), p1 = s.position(s.F()(f, 1)), p2 = s.position(s.F()(f, 2));
    const Eigen::Vector3d e = (p1 - p0).normalized(), nrm = (p1 - p0).cross(p2 - p0).normalized();
    out.row(f) = (1.0 + 0.01 * double(f)) * (std::cos(turn) * e + std::sin(turn) * nrm.cross(e));
  }
  return out;
}

struct Fixture {
  Surface a = test::grid_torus(kNu, kNv);
  Surface b = test::grid_torus(kNu, kNv, 3.0, 0.5);
  ReportInputs inputs() const {
    ReportInputs in;
    in.a = &a;
    in.b = &b;
    in.result = identity_result();
    return in;
  }
  /// A cross field with two +1/4 and one -1/2 vertex on A (the report does not check Poincaré-Hopf).
  ReportField cross() const {
    ReportField f{"4-direction field", 4, face_vectors(a, 0.3), face_vectors(b, 1.1), Eigen::VectorXi::Zero(a.num_vertices()),
                  Eigen::VectorXi::Zero(b.num_vertices())};
    f.index_a[17] = 1;
    f.index_a[3] = 1;
    f.index_a[150] = -2;
    f.index_b[40] = -1;
    return f;
  }
};

void expect_vectors(const std::string& html, const json& desc, const MatrixX3d& expected) {
  const auto values = blob<float>(html, desc);
  ASSERT_EQ(values.size(), size_t(3 * expected.rows()));
  for (Index f = 0; f < expected.rows(); ++f)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(values[3 * f + c], float(expected(f, c))) << "face " << f << " component " << c;
}

TEST(ReportFields, VectorsAndSingularitiesAreBlobsListedInTheMeta) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  in.fields.push_back({"harmonic field", 1, face_vectors(fx.a, 0), face_vectors(fx.b, 0.5), {}, {}});
  in.fields.push_back(fx.cross());
  in.samples_label = "cones";
  in.potentials_note = "φ of the field";
  const std::string html = html_of(in);
  const json meta = report_meta(html);
  ASSERT_TRUE(meta.contains("fields"));
  ASSERT_EQ(meta["fields"].size(), 2u);
  EXPECT_EQ(meta["fields"][0]["name"], "harmonic field");
  EXPECT_EQ(meta["fields"][0]["n"], 1);
  EXPECT_EQ(meta["fields"][1]["n"], 4);
  for (size_t j = 0; j < 2; ++j) {
    const json& field = meta["fields"][j];
    EXPECT_EQ(field["a"]["vectors"]["count"], 3 * fx.a.num_faces());
    EXPECT_EQ(field["b"]["vectors"]["count"], 3 * fx.b.num_faces());
    EXPECT_EQ(field["a"]["vectors"]["dtype"], "f32");
    expect_vectors(html, field["a"]["vectors"], in.fields[j].vectors_a);
    expect_vectors(html, field["b"]["vectors"], in.fields[j].vectors_b);
  }
  EXPECT_TRUE(meta["fields"][0]["a"]["singularities"].is_null());
  EXPECT_EQ(meta["fields"][0]["a"]["singularity_count"], 0);
  // Singular vertices: (vertex, index numerator) pairs in vertex order, only the nonzero ones.
  const json& cross_a = meta["fields"][1]["a"];
  EXPECT_EQ(cross_a["singularity_count"], 3);
  EXPECT_EQ(cross_a["singularities"]["dtype"], "i32");
  EXPECT_EQ(blob<std::int32_t>(html, cross_a["singularities"]), (std::vector<std::int32_t>{3, 1, 17, 1, 150, -2}));
  EXPECT_EQ(blob<std::int32_t>(html, meta["fields"][1]["b"]["singularities"]), (std::vector<std::int32_t>{40, -1}));
  EXPECT_EQ(meta["labels"]["samples"], "cones");
  EXPECT_EQ(meta["labels"]["potentials"], "φ of the field");
  // Every blob id is distinct, and the surfaces' geometry is still exact.
  std::set<std::string> ids;
  for (const char* side : {"a", "b"})
    for (const char* key : {"positions", "triangles"}) ids.insert(meta[side][key]["id"].get<std::string>());
  for (const auto& field : meta["fields"])
    for (const char* side : {"a", "b"}) {
      ids.insert(field[side]["vectors"]["id"].get<std::string>());
      if (!field[side]["singularities"].is_null()) ids.insert(field[side]["singularities"]["id"].get<std::string>());
    }
  EXPECT_EQ(ids.size(), 4u + 4u + 2u);
  EXPECT_EQ(blob<float>(html, meta["b"]["positions"])[5], float(fx.b.V()(1, 2)));
}

TEST(ReportFields, FieldOnOneSideOnly) {
  Fixture fx;
  ReportInputs in = fx.inputs();
  ReportField f = fx.cross();
  f.vectors_b.resize(0, 3);
  f.index_b.resize(0);
  in.fields.push_back(f);
  const json meta = report_meta(html_of(in));
  EXPECT_TRUE(meta["fields"][0]["b"].is_null());
  EXPECT_EQ(meta["fields"][0]["a"]["singularity_count"], 3);
}

TEST(ReportFields, ReportWithoutFieldsHasNoneOfTheNewKeys) {
  Fixture fx;
  const std::string html = html_of(fx.inputs());
  const json meta = report_meta(html);
  std::set<std::string> keys;
  for (const auto& [key, value] : meta.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"format", "title", "result_source", "result", "palette", "a", "b", "image_cycles_b"}));
  EXPECT_EQ(meta["format"], "homap-report-1");
  size_t blobs = 0;
  for (size_t at = html.find("id=\"homap-blob-"); at != std::string::npos; at = html.find("id=\"homap-blob-", at + 1)) ++blobs;
  EXPECT_EQ(blobs, 4u);  // positions and triangles per side
  // Adding a field leaves everything before it as it was: the surfaces' blobs come first, fields after.
  ReportInputs with = fx.inputs();
  with.fields.push_back(fx.cross());
  const std::string html_with = html_of(with);
  const json meta_with = report_meta(html_with);
  for (const char* side : {"a", "b"}) EXPECT_EQ(meta_with[side], meta[side]);
  for (int k = 0; k < 4; ++k) {
    const std::string id = "homap-blob-" + std::to_string(k);
    EXPECT_EQ(test::script_content(html_with, id), test::script_content(html, id));
  }
}

TEST(ReportFields, BadFields) {
  Fixture fx;
  auto with = [&](auto change) {
    ReportInputs in = fx.inputs();
    in.fields.push_back(fx.cross());
    change(in.fields.back());
    return in;
  };
  EXPECT_NO_THROW(html_of(with([](ReportField&) {})));
  expect_input_error(with([](ReportField& f) { f.name.clear(); }), "field 0 has no name");
  expect_input_error(with([](ReportField& f) { f.n = 3; }), "n = 3, expected 1 (vectors), 2 (lines) or 4");
  expect_input_error(with([](ReportField& f) {
                       f.vectors_a.resize(0, 3);
                       f.vectors_b.resize(0, 3);
                       f.index_a.resize(0);
                       f.index_b.resize(0);
                     }),
                     "vectors on neither side");
  expect_input_error(with([](ReportField& f) { f.vectors_b.conservativeResize(7, 3); }),
                     "has 7 vectors on B but grid_torus has 400 faces");
  expect_input_error(with([](ReportField& f) { f.vectors_a(12, 1) = NAN; }), "the vector of face 12 on A is not finite");
  expect_input_error(with([](ReportField& f) { f.vectors_b(5, 2) = INFINITY; }), "face 5 on B is not finite");
  expect_input_error(with([](ReportField& f) { f.index_a.conservativeResize(9); }),
                     "has 9 vertex indices on A but grid_torus has 200 vertices");
  expect_input_error(with([](ReportField& f) { f.vectors_b.resize(0, 3); }), "singularities on B but no vectors there");
  // The error names the field: its position and name.
  expect_input_error(with([](ReportField& f) { f.vectors_a(0, 0) = NAN; }), "report: field 0 (4-direction field)");
}

}  // namespace
}  // namespace homap
