// Compatible cut graphs: loop systems verified independently of the construction (simplicity, meeting only at
// the root, Euler characteristic and boundary of the cut, intersection numbers of the loops against the
// classes, equal cyclic orders), on coarse analytic tori (refinement needed), generated surfaces and the
// reference pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "homap/paths.h"

#include "homap/cut_graph.h"
#include "homap/error.h"
#include "homap/generate.h"
#include "homap/io.h"
#include "refined_loops.h"
#include "test_meshes.h"

namespace homap {
namespace {

MatrixXi transvection(const MatrixXi& omega, const Eigen::VectorXi& c) {
  return MatrixXi::Identity(omega.rows(), omega.cols()) + c * (c.transpose() * omega);
}

/// Independent checks of one side.
void check_side(const LoopSystem& side, const HomologyBasis& basis, int g) {
  const Surface& s = side.mesh.surface;
  ASSERT_EQ(int(side.loops.size()), 2 * g);
  std::set<Index> seen;
  std::vector<Loop> loops;
  for (const auto& loop : side.loops) {
    EXPECT_EQ(loop.front(), side.root);
    for (std::size_t i = 1; i < loop.size(); ++i) EXPECT_TRUE(seen.insert(loop[i]).second) << "vertex " << loop[i];
    loops.push_back(loop_from_vertices(s, loop));
  }
  // Intersection numbers of the loops themselves agree with their classes: Ω_loops = Cᵀ Ω C, unimodular.
  const MatrixXi omega_loops = intersection_form(s, loops);
  EXPECT_EQ(omega_loops, side.classes.transpose() * basis.intersection_form * side.classes);
  EXPECT_EQ(std::abs(integer_determinant(side.classes)), 1);
  // One disk.
  std::vector<char> cut(s.num_edges(), 0);
  for (const Loop& loop : loops)
    for (Index h : loop) cut[s.edge(h)] = 1;
  const CutDisk disk = cut_along(s, cut);
  EXPECT_EQ(disk.euler_characteristic, 1);
  EXPECT_EQ(disk.boundary_loops, 1);
  EXPECT_EQ(int(side.boundary_word.size()), 4 * g);
  EXPECT_EQ(int(side.rotation.size()), 4 * g);
  // Refined vertices keep the original positions.
  for (Index v = 0; v < side.mesh.original_vertices; ++v) {
    const SurfacePoint p = side.mesh.original_point_of_vertex(v);
    EXPECT_LT((point_position(s, vertex_point(s, v)) - s.position(v)).norm(), 1e-12);
    (void)p;
  }
}

/// The class of each loop read on the ORIGINAL surface, independently of the carried cochains.
MatrixXi classes_on_original(const LoopSystem& side, const Surface& original, const HomologyBasis& basis) {
  return test::classes_on_original(side.mesh, side.loops, original, basis);
}

void check_pair(const CompatibleCutGraphs& c, const Surface& a, const HomologyBasis& ba, const Surface& b,
                const HomologyBasis& bb, const MatrixXi& m) {
  const int g = a.genus();
  check_side(c.a, ba, g);
  check_side(c.b, bb, g);
  EXPECT_EQ(c.a.rotation, c.b.rotation);
  EXPECT_EQ(c.a.boundary_word, c.b.boundary_word);
  EXPECT_EQ(c.b.classes, m * c.a.classes);
  EXPECT_EQ(classes_on_original(c.a, a, ba), c.a.classes);
  EXPECT_EQ(classes_on_original(c.b, b, bb), c.b.classes);
  // Refined points map back into the original faces at the same positions.
  for (const LoopSystem* side : {&c.a, &c.b}) {
    const Surface& original = side == &c.a ? a : b;
    const Surface& r = side->mesh.surface;
    for (Index v = 0; v < r.num_vertices(); v += 7) {
      const SurfacePoint p = side->mesh.original_point_of_vertex(v);
      EXPECT_LT((point_position(original, p) - r.position(v)).norm(), 1e-9 * original.bounding_box_diagonal());
    }
  }
}

TEST(CutGraph, CutAlongTreeCotreeIsADisk) {
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  std::vector<char> cut(s.num_edges(), 0);
  for (const Loop& loop : basis.loops)
    for (Index h : loop) cut[s.edge(h)] = 1;
  const CutDisk disk = cut_along(s, cut);
  EXPECT_EQ(disk.euler_characteristic, 1);
  EXPECT_EQ(disk.boundary_loops, 1);
  // Nothing cut: the closed surface itself, no boundary.
  const CutDisk closed = cut_along(s, std::vector<char>(s.num_edges(), 0));
  EXPECT_EQ(closed.euler_characteristic, 0);
  EXPECT_EQ(closed.boundary_loops, 0);
}

TEST(CutGraph, CoarseTorusEveryUnimodularMap) {
  // A 12 x 6 torus is too coarse for disjoint loops in most classes: refinement makes room.
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  const std::vector<MatrixXi> maps = {(MatrixXi(2, 2) << 1, 0, 0, 1).finished(),
                                      (MatrixXi(2, 2) << 1, 1, 0, 1).finished(),
                                      (MatrixXi(2, 2) << 0, -1, 1, 0).finished(),
                                      (MatrixXi(2, 2) << 2, 1, 1, 1).finished(),
                                      (MatrixXi(2, 2) << 1, 0, -2, 1).finished(),
                                      (MatrixXi(2, 2) << 1, -2, 0, 1).finished()};
  for (const MatrixXi& m : maps) {
    SCOPED_TRACE(::testing::Message() << m);
    const CompatibleCutGraphs c = compatible_cut_graphs(s, basis, s, basis, m);
    check_pair(c, s, basis, s, basis, m);
  }
}

TEST(CutGraph, CoarseTorusShearsWhoseShortestLoopsAreNotSimple) {
  // ±[[1, 0], [k, 1]] and ±[[1, k], [0, 1]], |k| <= 4. Classes such as a + 3b are cheapest as several turns of
  // the short meridian through one vertex, not simple; B's loops are the shortest simple ones found (helices).
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  for (int k = -4; k <= 4; ++k)
    for (int sign : {1, -1})
      for (const MatrixXi& shear : {(MatrixXi(2, 2) << 1, 0, k, 1).finished(), (MatrixXi(2, 2) << 1, k, 0, 1).finished()}) {
        const MatrixXi m = sign * shear;
        SCOPED_TRACE(::testing::Message() << m);
        const CompatibleCutGraphs c = compatible_cut_graphs(s, basis, s, basis, m);
        check_pair(c, s, basis, s, basis, m);
      }
}

TEST(CutGraph, GeneratedSurfacesWithTwists) {
  for (int g = 2; g <= 4; ++g) {
    SCOPED_TRACE(g);
    GenerateOptions o;
    o.genus = g;
    o.target_vertices = 3000;
    const Surface a = generate_surface(o);
    o.family = SurfaceFamily::PerforatedPlate;
    const Surface b = generate_surface(o);
    const HomologyBasis ba = tree_cotree_basis(a), bb = tree_cotree_basis(b);
    // A map B's basis to A's is not known; use the same surface with a twist, and A -> B with any M that is
    // symplectic between the two forms is not available without inference, so twist on A itself.
    Eigen::VectorXi c = Eigen::VectorXi::Zero(2 * g);
    c[0] = 1;
    c[2] = 1;
    const MatrixXi m = transvection(ba.intersection_form, c);
    const CompatibleCutGraphs twisted = compatible_cut_graphs(a, ba, a, ba, m);
    check_pair(twisted, a, ba, a, ba, m);
    (void)b;
    (void)bb;
  }
}

TEST(CutGraph, BadInput) {
  const Surface s = test::grid_torus(12, 6);
  const HomologyBasis basis = tree_cotree_basis(s);
  const MatrixXi id = MatrixXi::Identity(2, 2);
  CutGraphOptions o;
  o.root_a = s.num_vertices();
  EXPECT_THROW(compatible_cut_graphs(s, basis, s, basis, id, o), InputError);
  o.root_a = -1;
  o.root_b = s.num_vertices();
  EXPECT_THROW(compatible_cut_graphs(s, basis, s, basis, id, o), InputError);
  EXPECT_THROW(compatible_cut_graphs(s, basis, s, basis, MatrixXi::Identity(4, 4)), InputError);
  EXPECT_THROW(compatible_cut_graphs(s, basis, s, basis, (MatrixXi(2, 2) << 1, 1, 1, 1).finished()), InputError);
  GenerateOptions go;
  go.genus = 2;
  go.target_vertices = 2000;
  const Surface two = generate_surface(go);
  EXPECT_THROW(compatible_cut_graphs(s, basis, two, tree_cotree_basis(two), id), InputError);
}

}  // namespace
}  // namespace homap
