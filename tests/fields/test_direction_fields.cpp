// n-direction fields: Levi-Civita holonomy, indices and turning numbers on analytic fields of a torus of
// revolution, and trivial-connection design with prescribed cones and turning numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "fields/connection.h"
#include "homap/error.h"
#include "homap/fields.h"
#include "homap/generate.h"
#include "test_meshes.h"

namespace homap {
namespace {

constexpr int kNu = 24, kNv = 12;

// Per-face vectors on grid_torus: the unit longitude direction t_u rotated in the tangent plane by `turns` x the
// longitude angle (counter-clockwise about the normal).
MatrixX3d torus_field(const Surface& s, double turns) {
  MatrixX3d out(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d c = (s.position(s.F()(f, 0)) + s.position(s.F()(f, 1)) + s.position(s.F()(f, 2))) / 3;
    const double a = std::atan2(c.y(), c.x());
    const Eigen::Vector3d n = s.face_normal(f);
    Eigen::Vector3d t(-std::sin(a), std::cos(a), 0);
    t = (t - t.dot(n) * n).normalized();
    out.row(f) = (std::cos(turns * a) * t + std::sin(turns * a) * n.cross(t)).transpose();
  }
  return out;
}

// Grid loops of grid_torus: around the big circle (+u) and around the tube (+v).
Loop longitude(const Surface& s) {
  std::vector<Index> v;
  for (int i = 0; i < kNu; ++i) v.push_back(i * kNv);
  return loop_from_vertices(s, v);
}
Loop meridian(const Surface& s) {
  std::vector<Index> v;
  for (int j = 0; j < kNv; ++j) v.push_back(j);
  return loop_from_vertices(s, v);
}

// The turning number (units of 1/n) along a loop, from the linear function t on the basis.
int turning_along(const Surface& s, const HomologyBasis& basis, const Eigen::VectorXi& t, const Loop& loop) {
  return t.dot(homology_coordinates(s, basis, loop));
}

TEST(Connection, HolonomyAroundEveryVertexIsTheAngleDefect) {
  for (const Surface& s : {test::grid_torus(), generate_surface({2, 1500, SurfaceFamily::RingChain})}) {
    const fields_detail::Connection c = fields_detail::levi_civita(s);
    EXPECT_NEAR(c.defect.sum(), 2 * M_PI * s.euler_characteristic(), 1e-9);
    for (Index v = 0; v < s.num_vertices(); ++v) {
      double total = 0;
      for (const Index x : fields_detail::crossings_around(s, v)) total += s.sign(x) * c.rho[s.edge(x)];
      EXPECT_NEAR(fields_detail::wrap_angle(total - c.defect[v]), 0, 1e-9) << "vertex " << v;
    }
  }
}

TEST(DirectionField, LongitudeFieldHasNoSingularitiesAndTurningZero) {
  const Surface s = test::grid_torus(kNu, kNv);
  const HomologyBasis basis = tree_cotree_basis(s);
  const Eigen::VectorXd angles = angles_of_face_vectors(s, torus_field(s, 0), "field");
  for (int n : {1, 2, 4}) {
    const DirectionFieldAnalysis r = analyze_direction_field(s, basis, angles, n);
    EXPECT_TRUE(r.singularities().empty()) << "n = " << n;
    EXPECT_EQ(r.turning_numbers, Eigen::VectorXi::Zero(2)) << "n = " << n;
    EXPECT_GT(r.dirichlet_energy, 0);  // the torus is curved: t_u is not parallel
  }
}

TEST(DirectionField, FieldTurningOnceAroundTheBigCircle) {
  const Surface s = test::grid_torus(kNu, kNv);
  const HomologyBasis basis = tree_cotree_basis(s);
  const Eigen::VectorXd angles = angles_of_face_vectors(s, torus_field(s, 1), "field");
  const DirectionFieldAnalysis one = analyze_direction_field(s, basis, angles, 1);
  EXPECT_TRUE(one.singularities().empty());
  EXPECT_EQ(turning_along(s, basis, one.turning_numbers, longitude(s)), 1);
  EXPECT_EQ(turning_along(s, basis, one.turning_numbers, meridian(s)), 0);
  // As a cross field the same rotation is 4 quarter turns.
  const DirectionFieldAnalysis cross = analyze_direction_field(s, basis, angles, 4);
  EXPECT_EQ(turning_along(s, basis, cross.turning_numbers, longitude(s)), 4);
  // A quarter turn is a valid cross field (not a vector field): turning 1/4.
  const Eigen::VectorXd quarter = angles_of_face_vectors(s, torus_field(s, 0.25), "field");
  const DirectionFieldAnalysis q = analyze_direction_field(s, basis, quarter, 4);
  EXPECT_TRUE(q.singularities().empty());
  EXPECT_EQ(turning_along(s, basis, q.turning_numbers, longitude(s)), 1);
}

TEST(DirectionField, DesignWithoutSingularitiesOnTheTorus) {
  const Surface s = test::grid_torus(kNu, kNv);
  const HomologyBasis basis = tree_cotree_basis(s);
  for (int n : {1, 4}) {
    for (const Eigen::Vector2i& t : {Eigen::Vector2i(0, 0), Eigen::Vector2i(1, -2)}) {
      const DirectionField field =
          design_direction_field(s, basis, n, Eigen::VectorXi::Zero(s.num_vertices()), t, 0.3);
      EXPECT_LT(field.connection_residual, 1e-9);
      EXPECT_TRUE(field.analysis.singularities().empty());
      EXPECT_EQ(field.analysis.turning_numbers, Eigen::VectorXi(t));
      EXPECT_NEAR(field.angles[0], 0.3, 1e-15);
    }
  }
  // The smoothest singularity-free field with turning numbers 0 is smoother than the longitude field.
  const DirectionField smooth = design_direction_field(s, basis, 1, Eigen::VectorXi::Zero(s.num_vertices()),
                                                       Eigen::VectorXi::Zero(2));
  const DirectionFieldAnalysis t_u =
      analyze_direction_field(s, basis, angles_of_face_vectors(s, torus_field(s, 0), "field"), 1);
  EXPECT_LE(smooth.analysis.rotation_norm, t_u.rotation_norm * (1 + 1e-9));
  EXPECT_GT(smooth.analysis.rotation_norm, 0);
}

TEST(DirectionField, DesignWithConesOnGenusTwo) {
  const Surface s = generate_surface({2, 3000, SurfaceFamily::RingChain});
  const HomologyBasis basis = tree_cotree_basis(s);
  struct Case {
    int n;
    std::vector<std::pair<Index, int>> cones;
  };
  const Index q = s.num_vertices() / 9;
  const std::vector<Case> cases{
      {1, {{q, -1}, {5 * q, -1}}},
      {2, {{q, -1}, {3 * q, -1}, {5 * q, -1}, {7 * q, -1}}},
      {4, {{q, -1}, {2 * q, -1}, {3 * q, -2}, {4 * q, -1}, {5 * q, -1}, {6 * q, -1}, {8 * q, -1}}},
      {4, {{q, -2}, {2 * q, -2}, {4 * q, 1}, {6 * q, -2}, {7 * q, -1}, {8 * q, -2}}},
  };
  Eigen::VectorXi t(4);
  t << 1, 0, -2, 3;
  for (const Case& c : cases) {
    Eigen::VectorXi index = Eigen::VectorXi::Zero(s.num_vertices());
    for (const auto& [v, k] : c.cones) index[v] = k;
    ASSERT_EQ(index.sum(), c.n * s.euler_characteristic());
    const DirectionField field = design_direction_field(s, basis, c.n, index, t);
    EXPECT_LT(field.connection_residual, 1e-8);
    EXPECT_EQ(field.analysis.vertex_index, index) << "n = " << c.n;
    EXPECT_TRUE(field.unrealized.empty() && field.turning_realized);
    EXPECT_EQ(field.analysis.vertex_index.sum(), c.n * s.euler_characteristic());
    EXPECT_EQ(field.analysis.turning_numbers, t) << "n = " << c.n;
  }
}

TEST(DirectionField, TransferCarriesConesAndTurningNumbersByTheCohomologyMap) {
  const Surface s = generate_surface({2, 2000, SurfaceFamily::RingChain});
  const HomologyBasis basis = tree_cotree_basis(s);
  Eigen::VectorXi index = Eigen::VectorXi::Zero(s.num_vertices());
  for (Index v : {100, 300, 500, 700, 900, 1100, 1300, 1700}) index[v] = -1;  // eight −1/4 cones
  Eigen::VectorXi t(4);
  t << 2, -1, 0, 1;
  const DirectionField on_a = design_direction_field(s, basis, 4, index, t);
  std::vector<Index> identity(size_t(s.num_vertices()));
  for (Index v = 0; v < s.num_vertices(); ++v) identity[size_t(v)] = v;
  const MatrixXi omega = basis.intersection_form;
  Eigen::VectorXi u(4);
  u << 0, 1, 1, 0;
  const MatrixXi twist = MatrixXi::Identity(4, 4) + u * u.transpose() * omega;
  for (const MatrixXi& m : {MatrixXi(MatrixXi::Identity(4, 4)), twist}) {
    const DirectionFieldTransfer r = transfer_direction_field(s, basis, s, basis, m, on_a.angles, 4, identity);
    EXPECT_EQ(r.on_a.vertex_index, index);
    EXPECT_EQ(r.on_a.turning_numbers, t);
    EXPECT_EQ(r.on_b.analysis.vertex_index, index);
    EXPECT_TRUE(r.on_b.unrealized.empty());
    EXPECT_EQ(r.turning_numbers_b, cohomology_map(m) * t);
    EXPECT_EQ(r.on_b.analysis.turning_numbers, cohomology_map(m) * t);
    // Along the image of every basis loop, the turning number is the one on A: Mᵀ t_B = t_A.
    EXPECT_EQ(m.transpose() * r.on_b.analysis.turning_numbers, t);
  }
  EXPECT_NE(cohomology_map(twist) * t, t);  // the twist changes them
}

TEST(DirectionField, AnalysisDoesNotDependOnTheFaceFrames) {
  // Rotating every face's corner order changes every frame (e1 is the first edge); the field's vectors, its
  // indices and turning numbers stay.
  const Surface s = generate_surface({2, 1500, SurfaceFamily::RingChain});
  const HomologyBasis basis = tree_cotree_basis(s);
  Eigen::VectorXi index = Eigen::VectorXi::Zero(s.num_vertices());
  for (Index v : {10, 400, 800, 1200}) index[v] = -1;  // four −1/2 cones of a line field
  Eigen::VectorXi t(4);
  t << 0, 1, -1, 2;
  const DirectionField field = design_direction_field(s, basis, 2, index, t);
  const MatrixX3d vectors = face_vectors_of_angles(s, field.angles);
  MatrixX3i rotated(s.num_faces(), 3);
  for (Index f = 0; f < s.num_faces(); ++f) rotated.row(f) << s.F()(f, 1), s.F()(f, 2), s.F()(f, 0);
  const Surface r(s.V(), rotated, "rotated");
  std::vector<std::vector<Index>> loops;
  for (const Loop& loop : basis.loops) loops.push_back(loop_vertices(s, loop));
  const HomologyBasis same = basis_from_vertex_loops(r, loops);
  const DirectionFieldAnalysis a = analyze_direction_field(r, same, angles_of_face_vectors(r, vectors, "v"), 2);
  EXPECT_EQ(a.vertex_index, index);
  EXPECT_EQ(a.turning_numbers, t);
  EXPECT_NEAR(a.dirichlet_energy, field.analysis.dirichlet_energy, 1e-9 * field.analysis.dirichlet_energy);
}

TEST(DirectionField, BadInput) {
  const Surface s = test::grid_torus();
  const HomologyBasis basis = tree_cotree_basis(s);
  const Eigen::VectorXi zero = Eigen::VectorXi::Zero(s.num_vertices());
  EXPECT_THROW(design_direction_field(s, basis, 3, zero, Eigen::VectorXi::Zero(2)), InputError);
  Eigen::VectorXi off = zero;
  off[5] = 1;
  try {
    design_direction_field(s, basis, 4, off, Eigen::VectorXi::Zero(2));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 1/4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(design_direction_field(s, basis, 1, Eigen::VectorXi::Zero(3), Eigen::VectorXi::Zero(2)), InputError);
  // A cone of index −1 of a cross field at a degree-6 vertex would turn by π/3 > π/4 per dual edge.
  Eigen::VectorXi concentrated = zero;
  concentrated[5] = -4, concentrated[50] = 4;
  try {
    design_direction_field(s, basis, 4, concentrated, Eigen::VectorXi::Zero(2));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5 (degree 6) cannot carry index -4/4"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(design_direction_field(s, basis, 1, zero, Eigen::VectorXi::Zero(3)), InputError);
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(s.num_faces());
  angles[9] = std::nan("");
  EXPECT_THROW(analyze_direction_field(s, basis, angles, 1), InputError);
  EXPECT_THROW(analyze_direction_field(s, basis, Eigen::VectorXd::Zero(2), 1), InputError);
  MatrixX3d vectors = face_vectors_of_angles(s, Eigen::VectorXd::Zero(s.num_faces()));
  vectors.row(4) = s.face_normal(4).transpose();
  try {
    angles_of_face_vectors(s, vectors, "v.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("v.txt: face 4"), std::string::npos) << e.what();
  }
  std::vector<Index> none(size_t(s.num_vertices()), -1);
  const Eigen::VectorXd field = angles_of_face_vectors(s, torus_field(s, 0), "f");
  // Singularity-free: no cone needs an image, so a map without images is fine.
  EXPECT_NO_THROW(transfer_direction_field(s, basis, s, basis, MatrixXi::Identity(2, 2), field, 1, none));
  EXPECT_THROW(transfer_direction_field(s, basis, s, basis, MatrixXi::Identity(4, 4), field, 1, none), InputError);
}

}  // namespace
}  // namespace homap
