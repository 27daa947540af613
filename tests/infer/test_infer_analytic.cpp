// Inference on maps whose homology action is known analytically (no shared data needed).
#include <gtest/gtest.h>

#include "homap/infer.h"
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
