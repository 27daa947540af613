// Smoothing of the homeomorphism (stretch-minimizing Tutte solves) and the pull of B's embedding toward an input
// map: every triangle stays positive, the overlay stays a bijection, the stretch / the distance to the targets
// decrease, the map still re-infers M; bad options are input errors.
#include <gtest/gtest.h>

#include "homap/error.h"
#include "homap/generate.h"
#include "homap/homeomorphism.h"
#include "homap/infer.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "test_meshes.h"

namespace homap {
namespace {

std::vector<std::vector<Index>> loops_of(const Surface& s, const HomologyBasis& basis) {
  std::vector<std::vector<Index>> out;
  for (const Loop& loop : basis.loops) out.push_back(loop_vertices(s, loop));
  return out;
}

struct Generated {
  Surface a, b;
  HomologyBasis ba, bb;
  std::vector<SurfacePoint> identity;  // vertex v of A -> vertex v of B: the input map, homology map I
};

Generated generated(int genus) {
  GenerateOptions o;
  o.genus = genus;
  o.target_vertices = 2500;
  o.family = genus % 2 ? SurfaceFamily::RingChain : SurfaceFamily::PerforatedPlate;
  Surface a = generate_surface(o);
  Surface b = test::deformed(a);
  HomologyBasis ba = tree_cotree_basis(a);
  HomologyBasis bb = basis_from_vertex_loops(b, loops_of(a, ba));
  std::vector<SurfacePoint> identity;
  for (Index v = 0; v < a.num_vertices(); ++v) identity.push_back(vertex_point(b, v));
  return {std::move(a), std::move(b), std::move(ba), std::move(bb), std::move(identity)};
}

/// Every triangle of both embeddings positive, areas summing to the polygon's, every vertex located.
void expect_bijective(const Homeomorphism& h, const Surface& a, const Surface& b) {
  for (const DiskEmbedding* e : {&h.embedding_a, &h.embedding_b}) {
    Index flipped = 0;
    for (const auto& f : e->disk.faces) {
      const Eigen::Vector2d p = e->uv.row(f[0]), q = e->uv.row(f[1]), r = e->uv.row(f[2]);
      flipped += ((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x()) <= 0;
    }
    EXPECT_EQ(flipped, 0);
    EXPECT_NO_THROW(verify_embedding(*e, "test"));
  }
  ASSERT_EQ(Index(h.a_to_b.size()), a.num_vertices());
  ASSERT_EQ(Index(h.b_to_a.size()), b.num_vertices());
  for (const SurfacePoint& p : h.a_to_b) ASSERT_TRUE(p.face >= 0 && p.face < b.num_faces());
  for (const SurfacePoint& p : h.b_to_a) ASSERT_TRUE(p.face >= 0 && p.face < a.num_faces());
}

MatrixXi reinferred(const Generated& g, const std::vector<SurfacePoint>& image) {
  InferOptions o;
  o.loops_a = loops_of(g.a, g.ba);
  o.loops_b = loops_of(g.b, g.bb);
  o.matching.time_limit = 30;
  const auto map = make_correspondence_map(g.a, g.b, vertex_correspondences(g.a, image), "vtpm");
  return infer_homology_map(g.a, g.b, *map, o).matching.homology_map;
}

TEST(Smoothing, LowersTheStretchOfBothEmbeddingsAndKeepsTheMap) {
  const Generated g = generated(3);
  const MatrixXi id = MatrixXi::Identity(6, 6);
  const Homeomorphism plain = homeomorphism(g.a, g.ba, g.b, g.bb, id);
  HomeomorphismOptions o;
  o.smoothing = 8;
  const Homeomorphism smooth = homeomorphism(g.a, g.ba, g.b, g.bb, id, o);
  expect_bijective(smooth, g.a, g.b);
  for (const auto* s : {&smooth.smoothing_a, &smooth.smoothing_b}) {
    EXPECT_GT(s->iterations, 0);
    EXPECT_LE(s->iterations, 8);
    EXPECT_LT(s->stretch_after, s->stretch_before);
    EXPECT_GE(s->stretch_after, 1.0) << "area-normalized L2 stretch is at least 1";
  }
  // Unsmoothed, the stats still report the Tutte stretch; the smoothing starts from the same embedding.
  EXPECT_EQ(plain.smoothing_a.iterations, 0);
  EXPECT_DOUBLE_EQ(plain.smoothing_a.stretch_before, smooth.smoothing_a.stretch_before);
  EXPECT_NEAR(embedding_stretch(smooth.cut.a.mesh.surface, smooth.embedding_a), smooth.smoothing_a.stretch_after, 1e-9);
  EXPECT_EQ(reinferred(g, smooth.a_to_b), id);
}

TEST(Smoothing, PullBringsTheMapCloserToItsTargets) {
  const Generated g = generated(2);
  const MatrixXi id = MatrixXi::Identity(4, 4);
  const Homeomorphism plain = homeomorphism(g.a, g.ba, g.b, g.bb, id);
  HomeomorphismOptions o;
  o.targets = g.identity;
  o.pull_rounds = 6;
  const Homeomorphism pulled = homeomorphism(g.a, g.ba, g.b, g.bb, id, o);
  expect_bijective(pulled, g.a, g.b);
  ASSERT_FALSE(pulled.pull.steps.empty());
  for (double step : pulled.pull.steps) EXPECT_TRUE(step > 0 && step <= 1) << step;
  EXPECT_LT(pulled.pull.residual_after, pulled.pull.residual_before);
  const MapDistance before = map_distance(g.b, plain.a_to_b, g.identity);
  const MapDistance after = map_distance(g.b, pulled.a_to_b, g.identity);
  EXPECT_EQ(after.compared, g.a.num_vertices());
  EXPECT_LT(after.mean, before.mean);
  // A's embedding is not touched by the pull.
  EXPECT_EQ(pulled.embedding_a.uv, plain.embedding_a.uv);
  EXPECT_EQ(reinferred(g, pulled.a_to_b), id);
}

TEST(Smoothing, MapDistanceIsRelativeToTheDiagonal) {
  const Surface s = test::grid_torus(12, 6);
  std::vector<SurfacePoint> x, y;
  for (Index v = 0; v < s.num_vertices(); ++v) x.push_back(vertex_point(s, v)), y.push_back(vertex_point(s, v));
  EXPECT_EQ(map_distance(s, x, y).mean, 0);
  y[0] = vertex_point(s, 5);
  y[1] = SurfacePoint{-1, 0, 0};
  const MapDistance d = map_distance(s, x, y);
  EXPECT_EQ(d.compared, s.num_vertices() - 1);
  const double expected = (s.position(0) - s.position(5)).norm() / s.bounding_box_diagonal();
  EXPECT_NEAR(d.max, expected, 1e-12);
  EXPECT_NEAR(d.mean, expected / double(d.compared), 1e-12);
  y.pop_back();
  EXPECT_THROW(map_distance(s, x, y), InputError);
}

TEST(Smoothing, BadOptionsAreInputErrors) {
  const Generated g = generated(2);
  const MatrixXi id = MatrixXi::Identity(4, 4);
  HomeomorphismOptions o;
  o.smoothing = -1;
  EXPECT_THROW(homeomorphism(g.a, g.ba, g.b, g.bb, id, o), InputError);
  o.smoothing = 0;
  o.pull_rounds = -2;
  EXPECT_THROW(homeomorphism(g.a, g.ba, g.b, g.bb, id, o), InputError);
  o.pull_rounds = 2;
  o.targets = g.identity;
  o.targets.pop_back();
  try {
    homeomorphism(g.a, g.ba, g.b, g.bb, id, o);
    ADD_FAILURE() << "wrong number of targets accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("targets for"), std::string::npos) << e.what();
  }
  o.targets = g.identity;
  o.targets[7].face = g.b.num_faces();
  try {
    homeomorphism(g.a, g.ba, g.b, g.bb, id, o);
    ADD_FAILURE() << "a target off B accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace homap
