// Catmull-Clark and sqrt(3) subdivision (src/generate/subdivide.h): counts per level, Euler characteristic,
// manifoldness and orientation (through Surface's validation), the masks on tiny meshes computed by hand, and
// digests of generated surfaces as the OpenMesh-based generator made them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "generate/subdivide.h"
#include "homap/error.h"
#include "homap/generate.h"

using namespace homap;
using namespace homap::subdivision;

namespace {

/// Cube [-1, 1]^3, quads counter-clockwise seen from outside.
QuadMesh cube() {
  QuadMesh m;
  for (int i = 0; i < 8; ++i) m.points.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  m.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

/// An n x n grid on a torus (genus 1): major radius 3, minor 1.
QuadMesh torus(int n) {
  QuadMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / n;
      m.points.push_back({(3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  auto id = [n](int i, int j) { return (i % n) * n + j % n; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

TriangleMesh triangulated(const QuadMesh& q) {
  TriangleMesh t{q.points, {}};
  for (const auto& f : q.quads) {
    t.triangles.push_back({f[0], f[1], f[2]});
    t.triangles.push_back({f[0], f[2], f[3]});
  }
  return t;
}

/// Regular tetrahedron with vertices at alternate cube corners.
TriangleMesh tetrahedron() {
  return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
}

/// Octahedron with vertices at ±e_k.
TriangleMesh octahedron() {
  TriangleMesh m{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, {}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

/// Edges of a closed oriented manifold: every directed edge once, and its reverse once (so every edge has
/// exactly two faces, consistently oriented). Returns the undirected edge count, or -1 when that fails.
template <size_t N>
long edge_count(const std::vector<std::array<int, N>>& faces) {
  std::set<std::pair<int, int>> directed;
  for (const auto& f : faces)
    for (size_t k = 0; k < N; ++k)
      if (!directed.insert({f[k], f[(k + 1) % N]}).second) return -1;
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) return -1;
  return long(directed.size() / 2);
}

Surface as_surface(const TriangleMesh& m) {
  MatrixX3d V(Index(m.points.size()), 3);
  for (size_t v = 0; v < m.points.size(); ++v) V.row(Index(v)) << m.points[v][0], m.points[v][1], m.points[v][2];
  MatrixX3i F(Index(m.triangles.size()), 3);
  for (size_t f = 0; f < m.triangles.size(); ++f) F.row(Index(f)) << m.triangles[f][0], m.triangles[f][1], m.triangles[f][2];
  return Surface(std::move(V), std::move(F), "subdivided");  // validates closed, manifold, oriented
}

void expect_point(const Point& p, double x, double y, double z) {
  EXPECT_NEAR(p[0], x, 1e-15);
  EXPECT_NEAR(p[1], y, 1e-15);
  EXPECT_NEAR(p[2], z, 1e-15);
}

std::uint64_t fnv1a(const void* data, size_t bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < bytes; ++i) h = (h ^ static_cast<const unsigned char*>(data)[i]) * 1099511628211ull;
  return h;
}

}  // namespace

TEST(CatmullClark, CountsEulerCharacteristicAndManifoldnessPerLevel) {
  for (const QuadMesh& control : {cube(), torus(4), torus(5)}) {
    const long chi = long(control.points.size()) - edge_count(control.quads) + long(control.quads.size());
    long v = long(control.points.size()), e = edge_count(control.quads), f = long(control.quads.size());
    for (int level = 1; level <= 3; ++level) {
      const QuadMesh m = catmull_clark(control, level);
      v += e + f;  // one new vertex per edge and per face
      e = 2 * e + 4 * f;
      f = 4 * f;
      ASSERT_EQ(long(m.points.size()), v) << "level " << level;
      ASSERT_EQ(long(m.quads.size()), f);
      ASSERT_EQ(edge_count(m.quads), e) << "not a closed oriented manifold at level " << level;
      EXPECT_EQ(v - e + f, chi);
      const Surface s = as_surface(triangulated(m));
      EXPECT_EQ(s.genus(), (2 - chi) / 2);
    }
  }
}

TEST(CatmullClark, CubeMasksByHand) {
  const QuadMesh m = catmull_clark(cube(), 1);
  ASSERT_EQ(m.points.size(), 26u);
  // Corner (valence 3): (n-2)/n P + (sum of neighbours + sum of face points) / n^2 = 1/3 + 1/9 + 1/9 = 5/9.
  for (int i = 0; i < 8; ++i) {
    const double x = i & 1 ? 1 : -1, y = i & 2 ? 1 : -1, z = i & 4 ? 1 : -1;
    expect_point(m.points[i], 5.0 / 9 * x, 5.0 / 9 * y, 5.0 / 9 * z);
  }
  // Edge points (ends and the two face centres averaged) have two coordinates ±3/4 and one 0; face points
  // are the face centres ±e_k. Edges in order of first appearance: the first face (0, 2, 3, 1) is z = -1.
  expect_point(m.points[8], -0.75, 0, -0.75);                    // edge 0-2
  expect_point(m.points[8 + 12], 0, 0, -1);                      // face 0
  std::multiset<int> zeros;
  for (int v = 8; v < 26; ++v) {
    int zero = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = std::abs(m.points[v][k]);
      EXPECT_TRUE(a < 1e-15 || std::abs(a - (v < 20 ? 0.75 : 1.0)) < 1e-15) << v;
      zero += a < 1e-15;
    }
    zeros.insert(zero);
  }
  EXPECT_EQ(zeros.count(1), 12u);
  EXPECT_EQ(zeros.count(2), 6u);
}

TEST(CatmullClark, ZeroStepsKeepsTheInput) {
  const QuadMesh c = cube(), m = catmull_clark(c, 0);
  EXPECT_EQ(m.points, c.points);
  EXPECT_EQ(m.quads, c.quads);
}

TEST(Sqrt3, CountsEulerCharacteristicAndManifoldnessPerLevel) {
  for (const TriangleMesh& control : {tetrahedron(), octahedron(), triangulated(torus(4))}) {
    long v = long(control.points.size()), e = edge_count(control.triangles), f = long(control.triangles.size());
    const long chi = v - e + f;
    for (int level = 1; level <= 4; ++level) {
      const TriangleMesh m = sqrt3(control, level);
      v += f;  // one new vertex per face
      e += 3 * f;
      f *= 3;
      ASSERT_EQ(long(m.points.size()), v) << "level " << level;
      ASSERT_EQ(long(m.triangles.size()), f);
      ASSERT_EQ(edge_count(m.triangles), e) << "not a closed oriented manifold at level " << level;
      EXPECT_EQ(as_surface(m).genus(), (2 - chi) / 2);
    }
  }
}

TEST(Sqrt3, TetrahedronAndOctahedronMasksByHand) {
  {
    // Valence 3: alpha = (4 - 2 cos(2 pi / 3)) / 9 = 5/9; P' = (1 - alpha) P + alpha / 3 * sum of neighbours,
    // and the neighbours of a tetrahedron corner sum to -P: P' = 4/9 P - 5/27 P = 7/27 P.
    const TriangleMesh t = tetrahedron(), m = sqrt3(t, 1);
    ASSERT_EQ(m.points.size(), 8u);
    for (int v = 0; v < 4; ++v) expect_point(m.points[v], 7.0 / 27 * t.points[v][0], 7.0 / 27 * t.points[v][1], 7.0 / 27 * t.points[v][2]);
    // New vertex of face f: its centroid, = -(opposite corner) / 3.
    const int opposite[4] = {3, 1, 2, 0};
    for (int f = 0; f < 4; ++f)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.points[4 + f][k], -t.points[opposite[f]][k] / 3, 1e-15);
    // The old edges are flipped: old corners touch only new vertices, and each new vertex its 3 corners and
    // the 3 neighbouring new vertices.
    std::map<int, std::set<int>> neighbours;
    for (const auto& tri : m.triangles)
      for (int k = 0; k < 3; ++k) neighbours[tri[k]].insert(tri[(k + 1) % 3]);
    for (int v = 0; v < 4; ++v) {
      EXPECT_EQ(neighbours[v].size(), 3u);
      for (int w : neighbours[v]) EXPECT_GE(w, 4);
    }
    for (int v = 4; v < 8; ++v) EXPECT_EQ(neighbours[v].size(), 6u);
  }
  {
    // Valence 4: alpha = (4 - 2 cos(pi / 2)) / 9 = 4/9; an octahedron corner's neighbours sum to 0: P' = 5/9 P.
    const TriangleMesh o = octahedron(), m = sqrt3(o, 1);
    for (int v = 0; v < 6; ++v) expect_point(m.points[v], 5.0 / 9 * o.points[v][0], 5.0 / 9 * o.points[v][1], 5.0 / 9 * o.points[v][2]);
    expect_point(m.points[6], 1.0 / 3, 1.0 / 3, 1.0 / 3);  // centroid of face (0, 2, 4)
  }
}

TEST(Subdivision, RejectsMeshesWithBoundaryOrNonManifoldEdges) {
  QuadMesh open = cube();
  open.quads.pop_back();
  EXPECT_THROW(catmull_clark(open, 1), InputError);
  TriangleMesh fin = tetrahedron();
  fin.points.push_back({0, 0, 5});
  fin.triangles.push_back({0, 1, 4});  // a third face on edge 0-1
  EXPECT_THROW(sqrt3(fin, 1), InputError);
  TriangleMesh bad_index = tetrahedron();
  bad_index.triangles[0][2] = 9;
  EXPECT_THROW(sqrt3(bad_index, 1), InputError);
}

// Generated surfaces, bit for bit as the OpenMesh-based generator (main before issue 21) made them: same vertex
// order and coordinates, same triangles. Digests are FNV-1a over V's and F's bytes, on this project's x86-64
// toolchain (Debian 12 GCC, no -march); a compiler that contracts to FMA would change V's digests, not F's.
TEST(Subdivision, GeneratedSurfacesAreTheOpenMeshOnesBitForBit) {
  struct Case {
    int genus, target;
    SurfaceFamily family;
    Index vertices;
    std::uint64_t v_digest, f_digest;
  };
  using enum SurfaceFamily;
  const Case cases[] = {
      {2, 2000, RingChain, 1798, 0x7726f9cebf9c4534ull, 0x9e97dfcf1fa4202cull},
      {2, 6000, RingChain, 5398, 0x31f86474a118af1cull, 0x2f1e1b7767f82fa4ull},  // homap example's A
      {2, 9000, RingChain, 9598, 0xb14ca2f8d2e526b2ull, 0xcfdddb47d38c581eull},  // and B
      {0, 500, RingChain, 488, 0x4468ec669e1a2d17ull, 0x205e00956ee31753ull},
      {3, 5000, PerforatedPlate, 4860, 0xc7403e1fd0b143a1ull, 0x4ad58c195f9b67bdull},
      {8, 20000, RingChain, 22738, 0x3cad54af0258f5f2ull, 0x895c76f93eee0602ull},
      {1, 300, PerforatedPlate, 288, 0x4a2b6eb4efdcc7bdull, 0x74d55b5dbdb26563ull},
  };
  for (const Case& c : cases) {
    const Surface s = generate_surface({c.genus, c.target, c.family});
    SCOPED_TRACE(s.source() + " target " + std::to_string(c.target));
    ASSERT_EQ(s.num_vertices(), c.vertices);
    EXPECT_EQ(fnv1a(s.F().data(), sizeof(Index) * size_t(s.F().size())), c.f_digest);
    EXPECT_EQ(fnv1a(s.V().data(), sizeof(double) * size_t(s.V().size())), c.v_digest);
  }
}
