#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>

#include "homap/error.h"
#include "homap/operators.h"
#include "test_meshes.h"

namespace homap {
namespace {

Surface regular_tetrahedron() {
  MatrixX3d V(4, 3);
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  MatrixX3i F(4, 3);
  F << 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2;
  return Surface(V, F, "tetrahedron");
}

double total_area(const Surface& s) {
  double a = 0;
  for (Index f = 0; f < s.num_faces(); ++f) a += s.face_area(f);
  return a;
}

TEST(Operators, ExteriorDerivativesComposeToZero) {
  const Surface s = test::grid_torus(9, 7);
  const SparseMatrix d0 = exterior_derivative0(s), d1 = exterior_derivative1(s);
  ASSERT_EQ(d0.rows(), s.num_edges());
  ASSERT_EQ(d0.cols(), s.num_vertices());
  ASSERT_EQ(d1.rows(), s.num_faces());
  ASSERT_EQ(d1.cols(), s.num_edges());
  EXPECT_EQ(SparseMatrix(d1 * d0).norm(), 0.0);
  // Every edge is in exactly two faces, with opposite signs (closed oriented surface).
  const Eigen::VectorXd column_sums = Eigen::RowVectorXd::Ones(s.num_faces()) * d1;
  EXPECT_EQ(column_sums.cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd phi = Eigen::VectorXd::LinSpaced(s.num_vertices(), 0, 1);
  const Eigen::VectorXd dphi = d0 * phi;
  for (Index e = 0; e < s.num_edges(); ++e) EXPECT_DOUBLE_EQ(dphi[e], phi[s.E()(e, 1)] - phi[s.E()(e, 0)]);
}

TEST(Operators, RegularTetrahedronWeightsAndMass) {
  const Surface s = regular_tetrahedron();
  const Eigen::VectorXd w = cotan_edge_weights(s);
  // Every angle is 60 degrees: w_e = 2 * cot(60°) / 2.
  for (Index e = 0; e < s.num_edges(); ++e) EXPECT_NEAR(w[e], 1.0 / std::sqrt(3.0), 1e-14);
  const Eigen::VectorXd m = lumped_mass(s);
  for (Index v = 0; v < s.num_vertices(); ++v) EXPECT_NEAR(m[v], total_area(s) / 4, 1e-14);
}

TEST(Operators, LaplacianIsPositiveSemiDefiniteWithConstantKernel) {
  const Surface s = test::grid_torus(11, 6);
  const SparseMatrix L = cotan_laplacian(s), d0 = exterior_derivative0(s);
  const Eigen::VectorXd w = cotan_edge_weights(s);
  EXPECT_LT(SparseMatrix(L - SparseMatrix(L.transpose())).norm(), 1e-14);
  EXPECT_LT(SparseMatrix(L - SparseMatrix(d0.transpose() * w.asDiagonal() * d0)).norm(), 1e-12);
  EXPECT_LT((L * Eigen::VectorXd::Ones(s.num_vertices())).cwiseAbs().maxCoeff(), 1e-12);
  // Off-diagonal entries are minus the edge weights.
  for (Index e = 0; e < s.num_edges(); ++e) EXPECT_DOUBLE_EQ(L.coeff(s.E()(e, 0), s.E()(e, 1)), -w[e]);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd x = Eigen::VectorXd::Random(s.num_vertices());
    EXPECT_GE(x.dot(L * x), 0.0);
  }
}

TEST(Operators, DirichletEnergyOfCoordinatesIsTwiceTheArea) {
  // For P1 functions Σ_c ∫|∇x_c|² = ∫ tr(tangent projector) = 2 · area, exactly on any triangle mesh.
  for (const Surface& s : {test::grid_torus(13, 8), test::grid_torus(5, 3, 1.0, 0.6), regular_tetrahedron()}) {
    const SparseMatrix L = cotan_laplacian(s);
    double energy = 0;
    for (int c = 0; c < 3; ++c) energy += s.V().col(c).dot(L * s.V().col(c));
    EXPECT_NEAR(energy, 2 * total_area(s), 1e-12 * total_area(s));
    EXPECT_NEAR(lumped_mass(s).sum(), total_area(s), 1e-12 * total_area(s));
  }
}

TEST(Operators, SolverMatchesEigenOnShiftedLaplacian) {
  const Surface s = test::grid_torus(20, 10);
  const SparseMatrix A = cotan_laplacian(s) + SparseMatrix(lumped_mass(s).asDiagonal());
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(s.num_vertices(), 3);
  const PositiveDefiniteSolver solver(A);
  EXPECT_EQ(solver.size(), s.num_vertices());
  const Eigen::MatrixXd x = solver.solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-10 * b.norm());
  const Eigen::SimplicialLDLT<SparseMatrix> reference(A);
  EXPECT_LT((x - reference.solve(b)).norm(), 1e-9 * x.norm());
  // The factorization is reused: a second solve gives the same answer.
  EXPECT_LT((solver.solve(b.col(1)) - x.col(1)).norm(), 1e-14 * x.norm());
}

TEST(Operators, SolverOnALargeMeshUsesNestedDissection) {
  // Above 100k unknowns the solver orders with METIS instead of AMD; the answer must not change in quality.
  const Surface s = test::grid_torus(400, 260);
  ASSERT_GE(s.num_vertices(), 100000);
  const SparseMatrix A = cotan_laplacian(s) + SparseMatrix(lumped_mass(s).asDiagonal());
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(s.num_vertices(), 2);
  const Eigen::MatrixXd x = PositiveDefiniteSolver(A).solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-10 * b.norm());
}

TEST(Operators, SolverRejectsBadMatrices) {
  SparseMatrix indefinite(2, 2);
  indefinite.insert(0, 0) = 1;
  indefinite.insert(1, 0) = 2;
  indefinite.insert(0, 1) = 2;
  indefinite.insert(1, 1) = 1;
  EXPECT_THROW(PositiveDefiniteSolver{indefinite}, NumericalError);
  SparseMatrix negative(3, 3);
  negative.setIdentity();
  negative *= -1.0;
  EXPECT_THROW(PositiveDefiniteSolver{negative}, NumericalError);
  EXPECT_THROW(PositiveDefiniteSolver{SparseMatrix(2, 3)}, NumericalError);
  SparseMatrix nan(1, 1);
  nan.insert(0, 0) = std::nan("");
  EXPECT_THROW(PositiveDefiniteSolver{nan}, NumericalError);
  SparseMatrix identity(3, 3);
  identity.setIdentity();
  const PositiveDefiniteSolver solver(identity);
  EXPECT_THROW(solver.solve(Eigen::MatrixXd::Ones(2, 1)), NumericalError);
  EXPECT_EQ(solver.solve(Eigen::MatrixXd::Ones(3, 2)), Eigen::MatrixXd::Ones(3, 2));
}

}  // namespace
}  // namespace homap
