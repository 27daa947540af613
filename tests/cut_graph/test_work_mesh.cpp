// The in-place refinement of the cut graph's working mesh against the rebuilt one (split_edges of period_mesh.h,
// a fresh Surface per round): the same vertices, faces, face correspondence and η after several rounds of random
// splits (matched by position, since the two number new vertices differently), consistent connectivity, and
// trials that undo exactly.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <tuple>

#include "cut_graph/period_mesh.h"
#include "cut_graph/work_mesh.h"
#include "homap/generate.h"
#include "homap/paths.h"
#include "test_meshes.h"

namespace homap {
namespace {

using cut_detail::PeriodMesh;
using cut_detail::WorkMesh;
using Point = std::tuple<double, double, double>;

Point key(const Eigen::Vector3d& x) { return {x[0], x[1], x[2]}; }

/// A face as its corners' positions, rotated to start at the smallest (orientation kept).
std::array<Point, 3> face_key(const std::array<Point, 3>& c) {
  const int k = int(std::min_element(c.begin(), c.end()) - c.begin());
  return {c[k], c[(k + 1) % 3], c[(k + 2) % 3]};
}

/// Everything observable of a work mesh, in its own numbering (for exact undo checks).
struct Snapshot {
  std::vector<Index> tail, opposite, edge, out, ends;
  std::vector<double> length;
  std::vector<int> eta;
  std::vector<Eigen::Vector3d> position;
  std::vector<Index> original_face;
  std::vector<Eigen::Matrix3d> coordinates;
  bool operator==(const Snapshot& o) const {
    return tail == o.tail && opposite == o.opposite && edge == o.edge && out == o.out && ends == o.ends &&
           length == o.length && eta == o.eta && position == o.position && original_face == o.original_face &&
           coordinates == o.coordinates;
  }
};

Snapshot snapshot(const WorkMesh& m) {
  Snapshot s;
  for (Index h = 0; h < m.num_halfedges(); ++h)
    s.tail.push_back(m.tail(h)), s.opposite.push_back(m.opposite(h)), s.edge.push_back(m.edge(h));
  for (Index v = 0; v < m.num_vertices(); ++v) s.out.push_back(m.vertex_halfedge(v)), s.position.push_back(m.position(v));
  for (Index e = 0; e < m.num_edges(); ++e) {
    s.ends.push_back(m.edge_vertex(e, 0)), s.ends.push_back(m.edge_vertex(e, 1));
    s.length.push_back(m.edge_length(e));
    s.eta.insert(s.eta.end(), m.eta(e), m.eta(e) + m.width());
  }
  const RefinedSurface r = m.refined_surface();
  s.original_face = r.original_face;
  s.coordinates = r.corner_coordinates;
  return s;
}

/// Connectivity invariants of the work mesh, and agreement with the Surface built from it.
void check_consistent(const WorkMesh& m) {
  for (Index h = 0; h < m.num_halfedges(); ++h) {
    const Index o = m.opposite(h);
    ASSERT_GE(o, 0);
    EXPECT_EQ(m.opposite(o), h);
    EXPECT_EQ(m.tail(o), m.head(h));
    EXPECT_EQ(m.edge(o), m.edge(h));
    const Index e = m.edge(h);
    EXPECT_EQ(std::min(m.tail(h), m.head(h)), m.edge_vertex(e, 0));
    EXPECT_EQ(std::max(m.tail(h), m.head(h)), m.edge_vertex(e, 1));
  }
  for (Index v = 0; v < m.num_vertices(); ++v) EXPECT_EQ(m.tail(m.vertex_halfedge(v)), v);
  for (Index e = 0; e < m.num_edges(); ++e)
    EXPECT_EQ(m.edge_length(e), (m.position(m.edge_vertex(e, 1)) - m.position(m.edge_vertex(e, 0))).norm());
  // η stays closed: it sums to zero around every face.
  for (Index f = 0; f < m.num_faces(); ++f)
    EXPECT_TRUE((m.along(3 * f) + m.along(3 * f + 1) + m.along(3 * f + 2)).isZero()) << "face " << f;
  const RefinedSurface r = m.refined_surface();
  EXPECT_EQ(r.surface.num_edges(), m.num_edges());
  for (Index v = 0; v < m.num_vertices(); ++v) {
    Index degree = 0, h = m.vertex_halfedge(v);
    do ++degree, h = m.next_around(h);
    while (h != m.vertex_halfedge(v));
    EXPECT_EQ(r.surface.degree(v), degree);
  }
}

/// The work mesh and the rebuilt mesh are the same refinement: vertices, faces with their original face and
/// corner coordinates, and η on every edge, matched by position.
void expect_same(const WorkMesh& w, const PeriodMesh& p) {
  const Surface& s = p.surface();
  ASSERT_EQ(w.num_vertices(), s.num_vertices());
  ASSERT_EQ(w.num_faces(), s.num_faces());
  ASSERT_EQ(w.num_edges(), s.num_edges());
  std::map<Point, Index> vertex_of;
  for (Index v = 0; v < s.num_vertices(); ++v) vertex_of[key(s.position(v))] = v;
  ASSERT_EQ(Index(vertex_of.size()), s.num_vertices());
  std::map<std::array<Point, 3>, Index> face_of;
  for (Index f = 0; f < s.num_faces(); ++f)
    face_of[face_key({key(s.position(s.F()(f, 0))), key(s.position(s.F()(f, 1))), key(s.position(s.F()(f, 2)))})] = f;
  const RefinedSurface r = w.refined_surface();
  for (Index f = 0; f < w.num_faces(); ++f) {
    std::array<Point, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = key(w.position(w.tail(3 * f + k)));
    const auto it = face_of.find(face_key(c));
    ASSERT_NE(it, face_of.end()) << "face " << f;
    const Index g = it->second;
    EXPECT_EQ(r.original_face[f], p.mesh.original_face[g]);
    // Corner coordinates row by row, matched by corner position.
    for (int k = 0; k < 3; ++k) {
      int j = 0;
      while (key(s.position(s.F()(g, j))) != c[k]) ++j;
      EXPECT_EQ(r.corner_coordinates[f].row(k), p.mesh.corner_coordinates[g].row(j));
    }
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      const Index u = vertex_of.at(key(w.position(w.tail(h)))), v = vertex_of.at(key(w.position(w.head(h))));
      const Index hs = s.find_halfedge(u, v);
      ASSERT_GE(hs, 0);
      EXPECT_EQ(w.along(h), p.along(hs)) << "halfedge " << h;
    }
  }
}

/// Random edge flags (about `share` of the edges, so that faces get one, two or three split edges).
std::vector<char> random_flags(Index edges, double share, std::mt19937& rng) {
  std::bernoulli_distribution pick(share);
  std::vector<char> flags(edges, 0);
  for (Index e = 0; e < edges; ++e) flags[e] = pick(rng);
  return flags;
}

/// The same flags in the rebuilt mesh's numbering (edges matched by their ends' positions).
std::vector<char> translate(const WorkMesh& w, const std::vector<char>& flags, const PeriodMesh& p) {
  const Surface& s = p.surface();
  std::map<Point, Index> vertex_of;
  for (Index v = 0; v < s.num_vertices(); ++v) vertex_of[key(s.position(v))] = v;
  std::vector<char> out(s.num_edges(), 0);
  for (Index e = 0; e < w.num_edges(); ++e)
    if (flags[e]) {
      const Index h = s.find_halfedge(vertex_of.at(key(w.position(w.edge_vertex(e, 0)))),
                                      vertex_of.at(key(w.position(w.edge_vertex(e, 1)))));
      out[s.edge(h)] = 1;
    }
  return out;
}

void compare_refinements(const Surface& s, int rounds, double share) {
  const HomologyBasis basis = tree_cotree_basis(s);
  const PeriodCochains cochains = period_cochains(s, basis);
  WorkMesh w(s, cochains);
  PeriodMesh p = cut_detail::period_mesh(s, cochains);
  std::mt19937 rng(5);
  for (int round = 0; round < rounds; ++round) {
    SCOPED_TRACE(round);
    const std::vector<char> flags = random_flags(w.num_edges(), share, rng);
    const std::vector<char> rebuilt_flags = translate(w, flags, p);
    w.split_edges(flags);
    p = cut_detail::split_edges(p, rebuilt_flags);
    check_consistent(w);
    expect_same(w, p);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(WorkMesh, SplitsAsTheRebuiltMeshOnATorus) { compare_refinements(test::grid_torus(12, 6), 4, 0.3); }

TEST(WorkMesh, SplitsAsTheRebuiltMeshOnAGenus3Surface) {
  GenerateOptions o;
  o.genus = 3;
  o.target_vertices = 1500;
  compare_refinements(generate_surface(o), 3, 0.15);
}

TEST(WorkMesh, SplittingNothingChangesNothing) {
  const Surface s = test::grid_torus(12, 6);
  WorkMesh w(s, period_cochains(s, tree_cotree_basis(s)));
  const Snapshot before = snapshot(w);
  w.split_edges(std::vector<char>(w.num_edges(), 0));
  EXPECT_TRUE(snapshot(w) == before);
}

TEST(WorkMesh, TrialsUndoExactlyAndNest) {
  const Surface s = test::grid_torus(12, 6);
  WorkMesh w(s, period_cochains(s, tree_cotree_basis(s)));
  std::mt19937 rng(11);
  w.split_edges(random_flags(w.num_edges(), 0.2, rng));  // outside any trial: kept
  const Snapshot start = snapshot(w);
  w.begin_trial();
  w.split_edges(random_flags(w.num_edges(), 0.2, rng));
  const Snapshot first = snapshot(w);
  w.begin_trial();
  w.split_edges(random_flags(w.num_edges(), 0.3, rng));
  w.split_edges(random_flags(w.num_edges(), 0.1, rng));
  w.rollback();  // the inner trial only
  EXPECT_TRUE(snapshot(w) == first);
  w.begin_trial();
  w.split_edges(random_flags(w.num_edges(), 0.3, rng));
  w.commit();  // kept inside the outer trial ...
  EXPECT_FALSE(snapshot(w) == first);
  w.split_edges(random_flags(w.num_edges(), 0.2, rng));
  w.rollback();  // ... and undone with it
  EXPECT_TRUE(snapshot(w) == start);
  check_consistent(w);
  // A rolled-back mesh refines like a fresh one.
  WorkMesh fresh = w;
  const std::vector<char> flags = random_flags(w.num_edges(), 0.25, rng);
  w.split_edges(flags);
  fresh.split_edges(flags);
  EXPECT_TRUE(snapshot(w) == snapshot(fresh));
}

}  // namespace
}  // namespace homap
