// PositiveDefiniteSolver::Reuse::Many: the same solutions as PositiveDefiniteSolver with its other analysis,
// below and above the size from which it orders by nested dissection.
#include <gtest/gtest.h>

#include "homap/error.h"
#include "homap/operators.h"
#include "test_meshes.h"

using namespace homap;

TEST(SolverReuse, SolvesAndRefactorizesLikeTheDefaultSolver) {
  for (const auto& [nu, nv] : {std::pair{24, 12}, std::pair{204, 100}}) {  // 288 and 20400 unknowns
    const Surface s = test::grid_torus(nu, nv);
    const SparseMatrix L = cotan_laplacian(s);
    SparseMatrix I(L.rows(), L.cols());
    I.setIdentity();
    const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(L.rows(), 3);
    const auto tuned =
        std::make_unique<PositiveDefiniteSolver>(SparseMatrix(L + 1e-2 * I), PositiveDefiniteSolver::Reuse::Many);
    for (double shift : {1e-2, 1.0}) {  // the same pattern, other values
      const SparseMatrix A = L + shift * I;
      if (shift != 1e-2) tuned->refactorize(A);
      const PositiveDefiniteSolver plain(A);
      const Eigen::MatrixXd x = tuned->solve(rhs);
      EXPECT_LT((A * x - rhs).norm() / rhs.norm(), 1e-10) << L.rows() << " unknowns, shift " << shift;
      EXPECT_LT((x - plain.solve(rhs)).norm() / x.norm(), 1e-10) << L.rows() << " unknowns, shift " << shift;
    }
  }
}

TEST(SolverReuse, RejectsWhatTheDefaultSolverRejects) {
  const Surface s = test::grid_torus(12, 6);
  const SparseMatrix L = cotan_laplacian(s);  // singular: constants in its kernel
  EXPECT_THROW(PositiveDefiniteSolver(SparseMatrix(-L), PositiveDefiniteSolver::Reuse::Many), NumericalError);
  SparseMatrix rectangular(3, 4);
  EXPECT_THROW(PositiveDefiniteSolver(rectangular, PositiveDefiniteSolver::Reuse::Many), NumericalError);
}
