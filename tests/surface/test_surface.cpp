#include <gtest/gtest.h>

#include "homap/error.h"
#include "homap/surface.h"
#include "test_meshes.h"

using namespace homap;

TEST(Surface, TorusCountsAndGenus) {
  const Surface s = test::grid_torus(8, 5);
  EXPECT_EQ(s.num_vertices(), 40);
  EXPECT_EQ(s.num_faces(), 80);
  EXPECT_EQ(s.num_edges(), 120);
  EXPECT_EQ(s.euler_characteristic(), 0);
  EXPECT_EQ(s.genus(), 1);
}

TEST(Surface, HalfedgeInvariants) {
  const Surface s = test::grid_torus(7, 6);
  for (Index h = 0; h < s.num_halfedges(); ++h) {
    const Index o = s.opposite(h);
    EXPECT_EQ(s.opposite(o), h);
    EXPECT_EQ(s.tail(o), s.head(h));
    EXPECT_EQ(s.head(o), s.tail(h));
    EXPECT_EQ(s.edge(o), s.edge(h));
    EXPECT_EQ(s.sign(h), -s.sign(o));
    EXPECT_EQ(s.head(h), s.tail(Surface::next(h)));
    EXPECT_EQ(Surface::next(Surface::prev(h)), h);
  }
  for (Index e = 0; e < s.num_edges(); ++e) {
    EXPECT_LT(s.E()(e, 0), s.E()(e, 1));
    EXPECT_EQ(s.tail(s.edge_halfedge(e)), s.E()(e, 0));
  }
  Index total_degree = 0;
  for (Index v = 0; v < s.num_vertices(); ++v) {
    EXPECT_EQ(s.tail(s.vertex_halfedge(v)), v);
    total_degree += s.degree(v);
  }
  EXPECT_EQ(total_degree, 2 * s.num_edges());
}

TEST(Surface, RejectsFlippedFace) {
  const Surface s = test::grid_torus(6, 5);
  MatrixX3i F = s.F();
  std::swap(F(7, 1), F(7, 2));
  try {
    Surface bad(s.V(), F, "t.obj");
    FAIL() << "accepted an inconsistently oriented surface";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inconsistently oriented"), std::string::npos) << e.what();
  }
}
