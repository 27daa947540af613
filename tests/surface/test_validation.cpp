// Array-level validation (the file-level cases, one hand-made file each, are in tests/io/test_validation.cpp).
#include <gtest/gtest.h>

#include "homap/error.h"
#include "homap/surface.h"
#include "test_meshes.h"

using namespace homap;

namespace {

std::string error_of(const MatrixX3d& V, const MatrixX3i& F) {
  try {
    Surface s(V, F, "arrays");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

}  // namespace

// Two tori glued at one vertex: every edge has two faces and it is orientable, but vertex 0 has two fans.
// The message must say so rather than count components or complain about orientation.
TEST(SurfaceValidation, PinchedVertexIsReportedAsNonManifold) {
  const Surface a = test::grid_torus(6, 4), b = test::grid_torus(5, 4);
  MatrixX3d V(a.num_vertices() + b.num_vertices() - 1, 3);
  V.topRows(a.num_vertices()) = a.V();
  V.bottomRows(b.num_vertices() - 1) = b.V().bottomRows(b.num_vertices() - 1).array() + 10.0;
  MatrixX3i F(a.num_faces() + b.num_faces(), 3);
  F.topRows(a.num_faces()) = a.F();
  for (Index f = 0; f < b.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Index v = b.F()(f, k);
      F(a.num_faces() + f, k) = v == 0 ? 0 : a.num_vertices() + v - 1;  // b's vertex 0 is a's vertex 0
    }
  const std::string m = error_of(V, F);
  EXPECT_NE(m.find("vertex 0 is non-manifold"), std::string::npos) << m;
  EXPECT_NE(m.find("2 fans"), std::string::npos) << m;
}

TEST(SurfaceValidation, ComponentCountAndFlippedComponent) {
  const Surface a = test::grid_torus(6, 4);
  const Index n = a.num_vertices(), m = a.num_faces();
  MatrixX3d V(3 * n, 3);
  MatrixX3i F(3 * m, 3);
  for (int c = 0; c < 3; ++c) {
    V.middleRows(c * n, n) = a.V().array() + 10.0 * c;
    F.middleRows(c * m, m) = a.F().array() + c * n;
  }
  EXPECT_NE(error_of(V, F).find("3 connected components"), std::string::npos);
  // One torus entirely flipped is still consistent within itself: the count is what is wrong.
  F.middleRows(m, m).col(1).swap(F.middleRows(m, m).col(2));
  EXPECT_NE(error_of(V, F).find("3 connected components"), std::string::npos);
}

TEST(SurfaceValidation, ErrorsNameTheFirstOffendingElement) {
  const Surface t = test::grid_torus(6, 5);
  MatrixX3i F = t.F();
  F(11, 2) = t.num_vertices() + 3;
  F(12, 0) = -1;
  EXPECT_NE(error_of(t.V(), F).find("face 11 refers to vertex 33"), std::string::npos);
  F = t.F();
  F(4, 1) = F(4, 0);
  EXPECT_NE(error_of(t.V(), F).find("face 4 is degenerate (repeated vertex"), std::string::npos);
  MatrixX3d V = t.V();
  V(7, 1) = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(V, t.F()).find("vertex 7 has a non-finite coordinate"), std::string::npos);
  EXPECT_NE(error_of(MatrixX3d(0, 3), MatrixX3i(0, 3)).find("no vertices"), std::string::npos);
}

TEST(SurfaceValidation, BoundaryLoopsOfAnOpenCylinder) {
  // Drop one ring of faces around the tube direction of a torus: an annulus with 2 boundary loops.
  const Surface t = test::grid_torus(8, 5);
  MatrixX3i F(t.num_faces() - 2 * 5, 3);
  Index k = 0;
  for (Index f = 0; f < t.num_faces(); ++f)
    if (f / (2 * 5) != 3) F.row(k++) = t.F().row(f);
  const std::string m = error_of(t.V(), F);
  EXPECT_NE(m.find("2 boundary loops"), std::string::npos) << m;
  EXPECT_NE(m.find("10 boundary edges"), std::string::npos) << m;
}

// Connectivity that is fine, coordinates that the operators cannot use: named, never a numerical failure later.
TEST(SurfaceValidation, DegenerateGeometryIsNamed) {
  // A flattened tetrahedron: vertex 3 on the segment between vertices 0 and 1.
  MatrixX3d flat(4, 3);
  flat << 0, 0, 0, 2, 0, 0, 1, 1, 0, 1, 0, 0;
  const MatrixX3i tetra = (MatrixX3i(4, 3) << 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2).finished();
  std::string m = error_of(flat, tetra);
  EXPECT_NE(m.find("face 2 is degenerate: it has zero area"), std::string::npos) << m;

  const Surface t = test::grid_torus(6, 5);
  MatrixX3d V = t.V();
  V(7, 2) = 1e16;
  EXPECT_NE(error_of(V, t.F()).find("vertex 7 has coordinate 1e+16, beyond the supported ±1e+15"), std::string::npos);
  V(7, 2) = 1e14;  // within the bound, but a needle: angles ~1e-14
  EXPECT_NE(error_of(V, t.F()).find("is degenerate: its angle at vertex"), std::string::npos);
  EXPECT_NE(error_of(t.V() * 1e-16, t.F()).find("below the supported 1e-15"), std::string::npos);
  Surface scaled(t.V() * 1e-12, t.F(), "small but fine");
  EXPECT_EQ(scaled.genus(), 1);
}

TEST(SurfaceValidation, SmallestAngleBoundIsSharp) {
  // Vertex 1 of a tetrahedron is moved so that the angle at vertex 0 in face (0, 1, 2) is `angle`.
  const MatrixX3i tetra = (MatrixX3i(4, 3) << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3).finished();
  auto with_angle = [](double angle) {
    MatrixX3d V(4, 3);
    V << 0, 0, 0, 1, std::tan(angle), 0, 1, 0, 0, 1, 0, 0.5;
    return V;
  };
  EXPECT_NO_THROW(Surface(with_angle(1.01e-5), tetra));
  EXPECT_NE(error_of(with_angle(0.99e-5), tetra).find("its angle at vertex 0 is 9.9e-06 rad"), std::string::npos);
}
