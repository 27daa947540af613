// Inference on maps whose homology action is known analytically (no shared data needed).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/infer.h"
#include "homap/result_format.h"
#include "homap/maps.h"
#include "test_meshes.h"

using namespace homap;

namespace {

constexpr int kN = 20;  // grid_torus(kN, kN): vertex (i, j) = i * kN + j

// The linear torus automorphism (i, j) -> (i, j + k i) (a k-fold Dehn twist) as a vertex-to-vertex map.
std::vector<SurfacePoint> shear(const Surface& s, int k) {
  std::vector<SurfacePoint> image;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) image.push_back(vertex_point(s, i * kN + ((j + k * i) % kN + kN) % kN));
  return image;
}

Loop grid_loop(const Surface& s, bool longitude) {
  std::vector<Index> vertices;
  for (int t = 0; t < kN; ++t) vertices.push_back(longitude ? t * kN : t);
  return loop_from_vertices(s, vertices);
}

}  // namespace

class TorusDehnTwist : public ::testing::TestWithParam<int> {};

TEST_P(TorusDehnTwist, HomologyMapIsTheShear) {
  const int k = GetParam();
  const Surface torus = test::grid_torus(kN, kN, 2.0, 0.9);
  const auto map = make_correspondence_map(torus, torus, vertex_correspondences(torus, shear(torus, k)), "v2v");
  const InferResult r = infer_homology_map(torus, torus, *map);
  ASSERT_EQ(r.matching.status, MatchingStatus::Optimal);
  const MatrixXi& M = r.matching.homology_map;
  EXPECT_EQ(MatrixXi(M.transpose() * r.basis_b.intersection_form * M), r.basis_a.intersection_form);
  // The shear sends the longitude (i direction) to longitude + k·meridian and fixes the meridian.
  const Eigen::VectorXi lon_a = homology_coordinates(torus, r.basis_a, grid_loop(torus, true));
  const Eigen::VectorXi mer_a = homology_coordinates(torus, r.basis_a, grid_loop(torus, false));
  const Eigen::VectorXi lon_b = homology_coordinates(torus, r.basis_b, grid_loop(torus, true));
  const Eigen::VectorXi mer_b = homology_coordinates(torus, r.basis_b, grid_loop(torus, false));
  EXPECT_EQ(Eigen::VectorXi(M * lon_a), Eigen::VectorXi(lon_b + k * mer_b)) << "k = " << k;
  EXPECT_EQ(Eigen::VectorXi(M * mer_a), mer_b) << "k = " << k;
}

INSTANTIATE_TEST_SUITE_P(Shears, TorusDehnTwist, ::testing::Values(0, 1, -1, 2));

TEST(Infer, ResultJsonHasTheDocumentedKeys) {
  const Surface torus = test::grid_torus(12, 12);
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < torus.num_vertices(); ++v) image.push_back(vertex_point(torus, v));
  const auto map = make_correspondence_map(torus, torus, vertex_correspondences(torus, image), "v2v");
  const InferResult r = infer_homology_map(torus, torus, *map);
  const std::string json = result_json(r, torus, torus);
  for (const char* key : {"\"genus\"", "\"homology_map\"", "\"cohomology_map\"", "\"intersection_form_a\"",
                          "\"intersection_form_b\"", "\"basis_a\"", "\"basis_b\"", "\"unconstrained_cohomology_map\"",
                          "\"objective\"", "\"lower_bound\"", "\"status\"", "\"runner_up\"",
                          "\"uninformative_columns\"", "\"map\"",
                          "\"timings\"", "\"samples\"", "\"clamped\"", "\"load\"", "\"solve\"", "\"total\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(r.matching.homology_map, MatrixXi::Identity(2, 2));
}

// H1 of a sphere is 0: the answer is the empty matrix, exactly and determined, whatever the map says.
TEST(Infer, GenusZeroGivesTheEmptyMap) {
  GenerateOptions o;
  o.genus = 0;
  o.target_vertices = 1000;
  const Surface sphere = generate_surface(o);
  ASSERT_EQ(sphere.genus(), 0);
  std::vector<SurfacePoint> image;
  for (Index v = 0; v < sphere.num_vertices(); ++v)
    image.push_back(vertex_point(sphere, (v * 7) % sphere.num_vertices()));  // any map at all
  const auto map = make_correspondence_map(sphere, sphere, vertex_correspondences(sphere, image), "v2v");
  const InferResult r = infer_homology_map(sphere, sphere, *map);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.matching.homology_map.size(), 0);
  EXPECT_EQ(r.matching.status, MatchingStatus::Optimal);
  EXPECT_EQ(r.confidence.support, Support::Determined);
  EXPECT_EQ(r.map_stats.kind, "v2v");
  EXPECT_TRUE(r.orientation.decided) << "the empty map satisfies both constraints";
  EXPECT_TRUE(r.confidence.warnings.empty());
  const nlohmann::json j = nlohmann::json::parse(result_json(r, sphere, sphere));
  EXPECT_EQ(j["orientation"], "preserving");
  EXPECT_EQ(j["genus"], 0);
  EXPECT_TRUE(j["homology_map"].is_array() && j["homology_map"].empty());
  EXPECT_TRUE(j["basis_a"].empty());
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["confidence"]["support"], "determined");
}

// pyFM's p2p_21 is the inverse direction: the source vertex of A for each vertex of B. For a bijection the
// correspondences are the v2v map's, so the inferred map is the same shear.
TEST(Infer, P2p21OfTheInverseShearGivesTheShear) {
  const Surface torus = test::grid_torus(kN, kN, 2.0, 0.9);
  const std::vector<SurfacePoint> image = shear(torus, 1);
  std::vector<Index> source(size_t(torus.num_vertices()), -1);
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) source[size_t(i * kN + (j + i) % kN)] = i * kN + j;  // shear(torus, 1)⁻¹
  const auto v2v = make_correspondence_map(torus, torus, vertex_correspondences(torus, image), "v2v");
  const auto p2p = make_correspondence_map(torus, torus, p2p_21_correspondences(torus, torus, source), "p2p_21");
  const InferResult expected = infer_homology_map(torus, torus, *v2v);
  const InferResult r = infer_homology_map(torus, torus, *p2p);
  EXPECT_EQ(r.matching.homology_map, expected.matching.homology_map);
  EXPECT_NE(r.matching.homology_map, MatrixXi::Identity(2, 2));
  EXPECT_NEAR(r.matching.objective, expected.matching.objective, 1e-9);
  source[3] = torus.num_vertices();
  EXPECT_THROW(p2p_21_correspondences(torus, torus, source), InputError);
  EXPECT_THROW(p2p_21_correspondences(torus, torus, std::vector<Index>(5, 0)), InputError);
}
