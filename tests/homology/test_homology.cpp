#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <random>

#include "homap/error.h"
#include "homap/homology.h"
#include "homap/io.h"
#include "test_meshes.h"

namespace homap {
namespace {

struct ReferenceMesh {
  const char* file;
  int genus;
};
const ReferenceMesh kReferenceMeshes[] = {
    {"reference/double_torus_round_iso.obj", 2}, {"reference/double_torus_blocky.obj", 2},
    {"reference/bob_tri.obj", 1},                {"reference/donut.obj", 1},
    {"reference/pretzel.obj", 3},                {"reference/three_hole_smooth.obj", 3},
    {"reference/pyramid_frame.obj", 4},          {"reference/eiffel_tower.obj", 4},
    {"reference/shrec07_108.off", 3},            {"reference/shrec07_105.off", 3},
    {"reference/komainu_a_25k.obj", 2},          {"reference/komainu_b_31k.obj", 2},
};

Surface tetrahedron() {
  MatrixX3d V(4, 3);
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  MatrixX3i F(4, 3);
  F << 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2;
  return Surface(V, F, "tetrahedron");
}

// grid_torus vertex (i, j) = i * nv + j: longitude runs over i, meridian over j.
std::vector<Index> longitude(int nu, int nv, int j) {
  std::vector<Index> v;
  for (int i = 0; i < nu; ++i) v.push_back(i * nv + j);
  return v;
}
std::vector<Index> meridian(int nv, int i) {
  std::vector<Index> v;
  for (int j = 0; j < nv; ++j) v.push_back(i * nv + j);
  return v;
}

Loop reversed(const Surface& s, const Loop& loop) {
  Loop r;
  for (auto it = loop.rbegin(); it != loop.rend(); ++it) r.push_back(s.opposite(*it));
  return r;
}

// Loop a followed by loop b; both must start at the same vertex.
Loop concatenated(const Surface& s, const Loop& a, const Loop& b) {
  EXPECT_EQ(s.tail(a[0]), s.tail(b[0]));
  Loop c = a;
  c.insert(c.end(), b.begin(), b.end());
  return c;
}

int pair(const Eigen::VectorXi& chain, const Eigen::VectorXi& cochain) { return chain.dot(cochain); }

Eigen::VectorXi face_sums(const Surface& s, const Eigen::VectorXi& cochain) {
  Eigen::VectorXi sums = Eigen::VectorXi::Zero(s.num_faces());
  for (Index h = 0; h < s.num_halfedges(); ++h) sums[Surface::face(h)] += s.sign(h) * cochain[s.edge(h)];
  return sums;
}

void expect_valid_loop(const Surface& s, const Loop& loop) {
  ASSERT_FALSE(loop.empty());
  for (size_t i = 0; i < loop.size(); ++i) ASSERT_EQ(s.head(loop[i]), s.tail(loop[(i + 1) % loop.size()]));
}

// An oracle independent of the Poincaré-dual code: the tree-cotree cohomology basis of a BFS tree and a BFS
// dual tree. ζ_k is 1 on generator edge k, 0 on the tree and the other generators, and closed (solved on the
// cotree by peeling leaves). (∮_c ζ_k)_k are the coordinates of [c] in the oracle's own generator basis.
std::vector<Eigen::VectorXi> oracle_cochains(const Surface& s) {
  const Index ne = s.num_edges();
  std::vector<char> kind(ne, 0);  // 0 unassigned, 1 tree, 2 cotree
  std::vector<char> seen(s.num_vertices(), 0);
  std::queue<Index> queue;
  seen[0] = 1;
  queue.push(0);
  while (!queue.empty()) {
    const Index u = queue.front();
    queue.pop();
    const Index h0 = s.vertex_halfedge(u);
    Index h = h0;
    do {
      if (!seen[s.head(h)]) {
        seen[s.head(h)] = 1;
        kind[s.edge(h)] = 1;
        queue.push(s.head(h));
      }
      h = s.next_around(h);
    } while (h != h0);
  }
  std::vector<Index> order, parent_edge(s.num_faces(), -1);
  std::vector<char> face_seen(s.num_faces(), 0);
  face_seen[0] = 1;
  queue.push(0);
  while (!queue.empty()) {
    const Index f = queue.front();
    queue.pop();
    order.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k, g = Surface::face(s.opposite(h));
      if (kind[s.edge(h)] == 0 && !face_seen[g]) {
        face_seen[g] = 1;
        kind[s.edge(h)] = 2;
        parent_edge[g] = s.edge(h);
        queue.push(g);
      }
    }
  }
  std::vector<Index> generators;
  for (Index e = 0; e < ne; ++e)
    if (kind[e] == 0) generators.push_back(e);
  EXPECT_EQ(Index(generators.size()), 2 * s.genus());
  std::vector<Eigen::VectorXi> cochains;
  for (const Index g : generators) {
    Eigen::VectorXi zeta = Eigen::VectorXi::Zero(ne);
    zeta[g] = 1;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const Index f = *it;
      if (parent_edge[f] < 0) continue;
      int sum = 0, parent_sign = 0;
      for (int k = 0; k < 3; ++k) {
        const Index h = 3 * f + k;
        if (s.edge(h) == parent_edge[f])
          parent_sign = s.sign(h);
        else
          sum += s.sign(h) * zeta[s.edge(h)];
      }
      zeta[parent_edge[f]] = -sum * parent_sign;
    }
    EXPECT_EQ(face_sums(s, zeta).cwiseAbs().maxCoeff(), 0);
    cochains.push_back(zeta);
  }
  return cochains;
}

MatrixXi oracle_coordinates(const Surface& s, const std::vector<Eigen::VectorXi>& zeta, const std::vector<Loop>& loops) {
  MatrixXi P(loops.size(), zeta.size());
  for (size_t i = 0; i < loops.size(); ++i)
    for (size_t k = 0; k < zeta.size(); ++k) P(i, k) = pair(loop_chain(s, loops[i]), zeta[k]);
  return P;
}

void expect_intersection_form_invariants(const Surface& s, const HomologyBasis& basis) {
  const MatrixXi& omega = basis.intersection_form;
  ASSERT_EQ(omega.rows(), 2 * s.genus());
  EXPECT_EQ(omega, MatrixXi(-omega.transpose()));
  EXPECT_EQ(std::abs(integer_determinant(omega)), 1);
  for (size_t a = 0; a < basis.loops.size(); ++a) {
    const Eigen::VectorXi dual_a = poincare_dual(s, basis.loops[a]);
    EXPECT_EQ(face_sums(s, dual_a).cwiseAbs().maxCoeff(), 0) << "dual of loop " << a << " is not closed";
    for (size_t b = 0; b < basis.loops.size(); ++b) {
      // ω(b, a) = chain_b · dual_a, and antisymmetry read the other way round.
      EXPECT_EQ(pair(loop_chain(s, basis.loops[b]), dual_a), omega(b, a));
      EXPECT_EQ(pair(loop_chain(s, basis.loops[a]), poincare_dual(s, basis.loops[b])), -omega(b, a));
    }
  }
}

TEST(IntersectionForm, TorusLongitudeMeridianSign) {
  const int nu = 12, nv = 8;
  const Surface s = test::grid_torus(nu, nv);
  const Loop a = loop_from_vertices(s, longitude(nu, nv, 0)), b = loop_from_vertices(s, meridian(nv, 0));
  MatrixXi expected(2, 2);
  expected << 0, 1, -1, 0;
  EXPECT_EQ(intersection_form(s, {a, b}), expected);
  EXPECT_EQ(intersection_form(s, {b, a}), MatrixXi(-expected));
  EXPECT_EQ(intersection_form(s, {a, reversed(s, b)}), MatrixXi(-expected));
  // Loops away from the shared vertex and on the inner side of the torus give the same form.
  EXPECT_EQ(intersection_form(s, {loop_from_vertices(s, longitude(nu, nv, nv / 2)),
                                  loop_from_vertices(s, meridian(nv, 5))}),
            expected);
}

TEST(IntersectionForm, DisjointAndSelfIntersectionsVanish) {
  const int nu = 12, nv = 8;
  const Surface s = test::grid_torus(nu, nv);
  const Loop a0 = loop_from_vertices(s, longitude(nu, nv, 0)), a3 = loop_from_vertices(s, longitude(nu, nv, 3));
  EXPECT_EQ(intersection_form(s, {a0, a3}), MatrixXi::Zero(2, 2));
  // Shared edges: a loop with itself, and a0 followed by the meridian twice against the meridian.
  const Loop b = loop_from_vertices(s, meridian(nv, 0));
  const Loop c = concatenated(s, concatenated(s, a0, b), b);
  const MatrixXi omega = intersection_form(s, {a0, b, c});
  EXPECT_EQ(omega.diagonal(), Eigen::VectorXi::Zero(3));
  EXPECT_EQ(omega(1, 2), -1);  // ω(b, a + 2b) = ω(b, a)
  EXPECT_EQ(omega(0, 2), 2);   // ω(a, a + 2b) = 2 ω(a, b)
  // A loop that backtracks (u -> v -> u) is null-homologous.
  const Loop spike = loop_from_vertices(s, {0, 1});
  EXPECT_EQ(intersection_form(s, {a0, b, spike}).col(2), Eigen::VectorXi::Zero(3));
  EXPECT_EQ(homology_coordinates(s, {{a0, b}, intersection_form(s, {a0, b}), -1}, c), Eigen::Vector2i(1, 2));
}

TEST(IntersectionForm, PoincareDualIsClosedAndPairsToOmega) {
  const Surface s = test::grid_torus(10, 7);
  const std::vector<Loop> loops = {loop_from_vertices(s, longitude(10, 7, 2)), loop_from_vertices(s, meridian(7, 4))};
  expect_intersection_form_invariants(s, {loops, intersection_form(s, loops), -1});
}

TEST(IntersectionForm, RejectsBrokenLoops) {
  const Surface s = test::grid_torus(6, 5);
  EXPECT_THROW(intersection_form(s, {Loop{}}), InputError);
  EXPECT_THROW(intersection_form(s, {Loop{0, 1}}), InputError);  // not consecutive
  EXPECT_THROW(poincare_dual(s, Loop{s.num_halfedges()}), InputError);
  EXPECT_THROW(loop_chain(s, Loop{-1}), InputError);
}

TEST(TreeCotree, TorusBasis) {
  const Surface s = test::grid_torus(16, 9);
  const HomologyBasis basis = tree_cotree_basis(s, {.root = 5});
  ASSERT_EQ(basis.loops.size(), 2u);
  EXPECT_EQ(basis.root, 5);
  for (const Loop& loop : basis.loops) {
    expect_valid_loop(s, loop);
    EXPECT_EQ(s.tail(loop.front()), 5);
  }
  expect_intersection_form_invariants(s, basis);
  // On this grid the shortest loops are a meridian (9 edges) and a longitude (16 edges), in that order.
  EXPECT_EQ(basis.loops[0].size(), 9u);
  EXPECT_EQ(basis.loops[1].size(), 16u);
}

TEST(TreeCotree, SphereHasNoLoops) {
  const HomologyBasis basis = tree_cotree_basis(tetrahedron());
  EXPECT_TRUE(basis.loops.empty());
  EXPECT_EQ(basis.intersection_form.size(), 0);
  EXPECT_EQ(integer_determinant(basis.intersection_form), 1);
}

TEST(TreeCotree, DefaultRootIsClosestToCentroid) {
  const Surface s = test::grid_torus(8, 6);
  const Eigen::RowVector3d centroid = s.V().colwise().mean();
  const HomologyBasis basis = tree_cotree_basis(s);
  for (Index v = 0; v < s.num_vertices(); ++v)
    EXPECT_LE((s.V().row(basis.root) - centroid).norm(), (s.V().row(v) - centroid).norm() + 1e-12);
}

TEST(TreeCotree, RejectsBadRoot) {
  const Surface s = test::grid_torus(6, 5);
  EXPECT_THROW(tree_cotree_basis(s, {.root = s.num_vertices()}), InputError);
}

// Root change: coordinates C of the new loops in the old basis (columns), computed by the oracle, must agree with
// homology_coordinates and transform Ω by congruence: Ω_new = Cᵀ Ω_old C.
// Returns whether the basis actually changed (C != I), so that the test is known to exercise something.
bool expect_root_change_congruence(const Surface& s, Index root_old, Index root_new) {
  const HomologyBasis old_basis = tree_cotree_basis(s, {.root = root_old});
  const HomologyBasis new_basis = tree_cotree_basis(s, {.root = root_new});
  const std::vector<Eigen::VectorXi> zeta = oracle_cochains(s);
  const MatrixXi P_old = oracle_coordinates(s, zeta, old_basis.loops);
  const MatrixXi P_new = oracle_coordinates(s, zeta, new_basis.loops);
  const MatrixXi C = (P_new * unimodular_inverse(P_old)).transpose();
  for (size_t j = 0; j < new_basis.loops.size(); ++j)
    EXPECT_EQ(homology_coordinates(s, old_basis, new_basis.loops[j]), Eigen::VectorXi(C.col(j))) << "loop " << j;
  EXPECT_EQ(new_basis.intersection_form, MatrixXi(C.transpose() * old_basis.intersection_form * C));
  return C != MatrixXi::Identity(C.rows(), C.cols());
}

TEST(TreeCotree, RootChangeIsACongruenceOnTorus) {
  const Surface s = test::grid_torus(14, 9);
  expect_root_change_congruence(s, 0, 70);
  expect_root_change_congruence(s, 3, 100);
}

TEST(TreeCotree, ReferenceMeshes) {
  HOMAP_REQUIRE_SHARED(probe, "reference/donut.obj");
  int changed_bases = 0;
  for (const ReferenceMesh& mesh : kReferenceMeshes) {
    SCOPED_TRACE(mesh.file);
    const std::string path = test::shared_data(mesh.file);
    ASSERT_FALSE(path.empty());
    const Surface s = read_surface(path);
    ASSERT_EQ(s.genus(), mesh.genus);
    const HomologyBasis basis = tree_cotree_basis(s);
    ASSERT_EQ(basis.loops.size(), size_t(2 * mesh.genus));
    for (const Loop& loop : basis.loops) {
      expect_valid_loop(s, loop);
      EXPECT_EQ(s.tail(loop.front()), basis.root);
    }
    expect_intersection_form_invariants(s, basis);
    changed_bases += expect_root_change_congruence(s, basis.root, s.num_vertices() / 3);
    // The vertex sequences read back as the same basis.
    std::vector<std::vector<Index>> vertex_loops;
    for (const Loop& loop : basis.loops) vertex_loops.push_back(loop_vertices(s, loop));
    EXPECT_EQ(basis_from_vertex_loops(s, vertex_loops).intersection_form, basis.intersection_form);
  }
  EXPECT_GT(changed_bases, 0) << "no root change changed the homology basis";
}

TEST(UserLoops, AcceptsABasisAndRoundTrips) {
  const int nu = 9, nv = 6;
  const Surface s = test::grid_torus(nu, nv);
  const HomologyBasis basis = basis_from_vertex_loops(s, {longitude(nu, nv, 1), meridian(nv, 2)});
  EXPECT_EQ(basis.root, -1);
  EXPECT_EQ(loop_vertices(s, basis.loops[0]), longitude(nu, nv, 1));
  EXPECT_EQ(loop_vertices(s, basis.loops[1]), meridian(nv, 2));
  EXPECT_EQ(basis.intersection_form(0, 1), 1);
}

TEST(UserLoops, RejectsBadLoops) {
  const int nu = 9, nv = 6;
  const Surface s = test::grid_torus(nu, nv);
  auto message = [&](const std::vector<std::vector<Index>>& loops) {
    try {
      basis_from_vertex_loops(s, loops);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({longitude(nu, nv, 0)}).find("expected 2g = 2 loops"), std::string::npos);
  EXPECT_NE(message({longitude(nu, nv, 0), longitude(nu, nv, 2)}).find("determinant 0"), std::string::npos);
  std::vector<Index> jump = meridian(nv, 0);
  jump[3] = 4 * nv + 3;
  const std::string jump_message = message({longitude(nu, nv, 0), jump});
  EXPECT_NE(jump_message.find("loop 1"), std::string::npos) << jump_message;
  EXPECT_NE(jump_message.find("not adjacent"), std::string::npos) << jump_message;
  std::vector<Index> out_of_range = meridian(nv, 0);
  out_of_range[2] = s.num_vertices();
  EXPECT_NE(message({out_of_range, longitude(nu, nv, 0)}).find("out of range"), std::string::npos);
  EXPECT_NE(message({{7}, longitude(nu, nv, 0)}).find("at least 2 vertices"), std::string::npos);
  // Twice the meridian: |det| = 4.
  std::vector<Index> twice = meridian(nv, 0);
  twice.insert(twice.end(), twice.begin(), twice.end());
  EXPECT_NE(message({longitude(nu, nv, 0), twice}).find("determinant 4"), std::string::npos);
}

MatrixXi random_unimodular(int n, std::mt19937& rng) {
  MatrixXi A = MatrixXi::Identity(n, n);
  std::uniform_int_distribution<int> index(0, n - 1), factor(-2, 2);
  for (int step = 0; step < 4 * n; ++step) {
    const int i = index(rng), j = index(rng);
    if (i != j) A.row(i) += factor(rng) * A.row(j);
  }
  if (n > 1) A.row(0).swap(A.row(n - 1));
  return A;
}

long long laplace_determinant(const MatrixXi& A) {
  const Index n = Index(A.rows());
  if (n == 0) return 1;
  long long det = 0;
  for (Index j = 0; j < n; ++j) {
    MatrixXi minor(n - 1, n - 1);
    for (Index r = 1; r < n; ++r)
      for (Index c = 0, k = 0; c < n; ++c)
        if (c != j) minor(r - 1, k++) = A(r, c);
    det += (j % 2 ? -1 : 1) * A(0, j) * laplace_determinant(minor);
  }
  return det;
}

TEST(IntegerLinearAlgebra, DeterminantMatchesLaplaceExpansion) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> entry(-3, 3);
  for (int n = 0; n <= 6; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      MatrixXi A(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) A(i, j) = entry(rng);
      if (trial == 0 && n > 1) A.row(1) = A.row(0);  // singular, zero pivot path
      EXPECT_EQ(integer_determinant(A), laplace_determinant(A));
    }
  MatrixXi zero_pivot(2, 2);
  zero_pivot << 0, 1, 1, 0;
  EXPECT_EQ(integer_determinant(zero_pivot), -1);
  EXPECT_THROW(integer_determinant(MatrixXi(2, 3)), InputError);
}

TEST(IntegerLinearAlgebra, UnimodularInverseIsExact) {
  std::mt19937 rng(11);
  for (int n : {1, 2, 4, 8, 16, 32}) {
    const MatrixXi A = random_unimodular(n, rng);
    ASSERT_EQ(std::abs(integer_determinant(A)), 1);
    const MatrixXi inverse = unimodular_inverse(A);
    EXPECT_EQ(MatrixXi(A * inverse), MatrixXi::Identity(n, n));
    EXPECT_EQ(MatrixXi(inverse * A), MatrixXi::Identity(n, n));
  }
  MatrixXi symplectic = MatrixXi::Zero(4, 4);
  symplectic.topRightCorner(2, 2).setIdentity();
  symplectic.bottomLeftCorner(2, 2) = -MatrixXi::Identity(2, 2);
  EXPECT_EQ(unimodular_inverse(symplectic), MatrixXi(-symplectic));
  MatrixXi two = MatrixXi::Identity(2, 2) * 2;
  EXPECT_THROW(unimodular_inverse(two), InputError);
  EXPECT_THROW(unimodular_inverse(MatrixXi::Zero(3, 3)), InputError);
}

}  // namespace
}  // namespace homap
