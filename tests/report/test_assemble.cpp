// Report assembly (report.h): from an inference just run and from a stored result.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "homap/infer.h"
#include "homap/report.h"
#include "homap/result_format.h"
#include "test_meshes.h"

namespace homap {
namespace {

std::unique_ptr<InputMap> identity_map(const Surface& a) {
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < a.num_vertices(); ++v) image.push_back(vertex_point(a, v));
  return make_correspondence_map(a, a, vertex_correspondences(a, image), "v2v");
}

TEST(ReportAssembly, FromAnInference) {
  const Surface a = test::grid_torus(12, 8);
  const auto map = identity_map(a);
  const InferResult r = infer_homology_map(a, a, *map);
  std::string note;
  const ReportInputs in = inference_report(r, a, a, *map, "out/result.json", &note);
  EXPECT_TRUE(note.empty()) << note;
  EXPECT_EQ(in.result_source, "out/result.json");
  EXPECT_EQ(in.result, nlohmann::json::parse(result_json(r, a, a)));
  EXPECT_EQ(in.samples_a.size(), size_t(a.num_vertices()));  // below 4000: every correspondence
  EXPECT_EQ(in.samples_b.size(), in.samples_a.size());
  ASSERT_EQ(in.potentials_a.rows(), a.num_vertices());
  EXPECT_EQ(in.potentials_a.cols(), 2);
  EXPECT_EQ(in.potentials_b.cols(), 2);
  const double turn = std::arg(r.potentials_a(3, 1)) / (2 * M_PI);
  EXPECT_EQ(in.potentials_a(3, 1), turn);
  ASSERT_EQ(in.image_cycles_b.size(), 2u);  // the identity: each image loop is in the class of A's loop
  for (size_t j = 0; j < 2; ++j) {
    const Eigen::VectorXi h = homology_coordinates(a, r.basis_b, loop_from_vertices(a, in.image_cycles_b[j]));
    EXPECT_EQ(h, Eigen::VectorXi(r.matching.homology_map.col(Index(j))));
  }
  std::ostringstream html;
  write_report_html(html, in);
  EXPECT_NE(html.str().find("homap-meta"), std::string::npos);
}

TEST(ReportAssembly, FromAStoredResult) {
  const Surface a = test::grid_torus(12, 8);
  const auto map = identity_map(a);
  const StoredResult stored = parse_result(nlohmann::json::parse(result_json(infer_homology_map(a, a, *map), a, a)), "r.json", a, a);
  const ReportInputs plain = stored_result_report(stored, a, a, false);
  EXPECT_EQ(plain.result, stored.json);
  EXPECT_EQ(plain.result_source, "r.json");
  EXPECT_EQ(plain.potentials_a.size(), 0);
  const ReportInputs with = stored_result_report(stored, a, a, true);
  EXPECT_EQ(with.potentials_a.rows(), a.num_vertices());
  EXPECT_EQ(with.potentials_b.cols(), 2);
  EXPECT_TRUE(with.potentials_a.allFinite());
}

}  // namespace
}  // namespace homap
