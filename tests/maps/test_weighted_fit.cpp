// WeightedFit (the point-map fits): the assembled systems and the conjugate-gradient refits of cross-validation
// folds against direct solves of the same least-squares problems.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>

#include "maps/transport.h"
#include "maps/weighted_fit.h"
#include "test_meshes.h"

using namespace homap;
using maps_detail::WeightedFit;

namespace {

// Evaluation matrix of `samples` random points in random faces of s (barycentric rows), some on edges/vertices.
SparseMatrix random_evaluation(const Surface& s, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < samples; ++i) {
    const Index f = Index(rng() % unsigned(s.num_faces()));
    double u = u01(rng), v = u01(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    if (i % 7 == 0) v = 0;          // on an edge: two nonzeros
    if (i % 11 == 0) u = v = 0;     // on a vertex: one nonzero
    const double w[3] = {1 - u - v, u, v};
    for (int k = 0; k < 3; ++k)
      if (w[k] != 0) t.emplace_back(i, s.F()(f, k), w[k]);
  }
  SparseMatrix P(samples, s.num_vertices());
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

Eigen::MatrixXcd random_values(Index rows, Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXcd d(rows, cols);
  for (Index i = 0; i < d.size(); ++i) d.data()[i] = {g(rng), g(rng)};
  return d;
}

// The minimizer of Σ c_i |(P z)_i − d_i|² + w zᴴ S z by the normal equations and Eigen's own LDLᵀ.
Eigen::MatrixXcd reference_fit(const SparseMatrix& P, const SparseMatrix& S, const Eigen::VectorXd& c, double w,
                               const Eigen::MatrixXcd& d) {
  const SparseMatrix K = w * S + SparseMatrix(SparseMatrix(P.transpose()) * c.asDiagonal() * P);
  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(K);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::MatrixXcd rhs = SparseMatrix(P.transpose()) * (c.asDiagonal() * d);
  Eigen::MatrixXcd z(rhs.rows(), rhs.cols());
  z.real() = ldlt.solve(Eigen::MatrixXd(rhs.real()));
  z.imag() = ldlt.solve(Eigen::MatrixXd(rhs.imag()));
  return z;
}

double relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).norm() / std::max(1e-300, b.norm());
}

}  // namespace

TEST(WeightedFit, FitsEqualTheNormalEquationsForAnyWeightsAndSmoothness) {
  const Surface s = test::grid_torus(16, 8);
  const SparseMatrix S = maps_detail::smoothness_term(s, 1.0);
  const SparseMatrix P = random_evaluation(s, 300, 1);
  const WeightedFit fits(P, S);
  const Eigen::MatrixXcd d = random_values(P.rows(), 3, 2);
  Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(P.rows(), 0.001, 1.0);
  for (double w : {1e-3, 1.0, 1e3}) {
    EXPECT_LT(relative_difference(fits.fit(c, w, d), reference_fit(P, S, c, w, d)), 1e-9) << "w = " << w;
    c.reverseInPlace();  // a new factorization of the same pattern with other weights
    EXPECT_LT(relative_difference(fits.fit(c, w, d), reference_fit(P, S, c, w, d)), 1e-9) << "w = " << w;
  }
  EXPECT_EQ(fits.counters().factorizations, 6);
}

TEST(WeightedFit, RefitsOfSparseFoldsEqualTheirFactorizedFits) {
  const Surface s = test::grid_torus(16, 8);
  const SparseMatrix S = maps_detail::smoothness_term(s, 1.0);
  for (int samples : {4, 12, 120}) {
    const SparseMatrix P = random_evaluation(s, samples, unsigned(samples));
    const Eigen::MatrixXcd d = random_values(P.rows(), 2, 3);
    Eigen::VectorXd base = Eigen::VectorXd::Ones(P.rows());
    base[0] = 0.25;  // consensus-like weights, not all equal
    for (double w : {1e-3, 1e-1, 10.0}) {
      const WeightedFit fits(P, S);
      int folds_refitted = 0;
      for (const Eigen::VectorXd& c : maps_detail::fold_weights(base)) {
        const Index changed = Index((c.array() != base.array()).count());
        const Eigen::MatrixXcd expected = reference_fit(P, S, c, w, d);
        const int before = fits.counters().factorizations;
        EXPECT_LT(relative_difference(fits.refit(c, base, w, d), expected), 1e-9)
            << samples << " samples, w = " << w << ", " << changed << " changed";
        const bool iterative = WeightedFit::refits_iteratively(changed, Index(d.cols()));
        folds_refitted += iterative;
        // A sparse fold reuses base's factorization; a denser one is factorized.
        if (!iterative) {
          EXPECT_EQ(fits.counters().factorizations, before + 1);
        }
      }
      if (samples <= 12) {
        EXPECT_EQ(folds_refitted, 3);
        EXPECT_EQ(fits.counters().factorizations, 1) << "only base's system, w = " << w;
        EXPECT_GT(fits.counters().iterations, 0);
      }
      EXPECT_EQ(fits.counters().fallbacks, 0) << samples << " samples, w = " << w;
    }
  }
}

TEST(WeightedFit, AFoldWithoutChangesIsBasesFit) {
  const Surface s = test::grid_torus(12, 6);
  const SparseMatrix S = maps_detail::smoothness_term(s, 1.0);
  const SparseMatrix P = random_evaluation(s, 10, 5);
  const WeightedFit fits(P, S);
  const Eigen::VectorXd base = Eigen::VectorXd::Ones(P.rows());
  const Eigen::MatrixXcd d = random_values(P.rows(), 1, 6);
  EXPECT_LT(relative_difference(fits.refit(base, base, 0.1, d), fits.fit(base, 0.1, d)), 1e-12);
  EXPECT_EQ(fits.counters().factorizations, 1);
}

namespace {

// A dense map's evaluation: a sample at every vertex (as a face corner) and `extra` random ones.
SparseMatrix dense_evaluation(const Surface& s, int extra, unsigned seed) {
  const SparseMatrix random = random_evaluation(s, extra, seed);
  std::vector<Eigen::Triplet<double>> t;
  for (Index v = 0; v < s.num_vertices(); ++v) t.emplace_back(v, v, 1.0);
  for (Index j = 0; j < Index(random.outerSize()); ++j)
    for (SparseMatrix::InnerIterator it(random, j); it; ++it)
      t.emplace_back(s.num_vertices() + it.row(), it.col(), it.value());
  SparseMatrix P(s.num_vertices() + extra, s.num_vertices());
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

}  // namespace

TEST(WeightedFit, LargeDenseFitsIterateToTheNormalEquationsSolution) {
  const Surface s = test::grid_torus(24, 12);
  const SparseMatrix S = maps_detail::smoothness_term(s, 1.0);
  const SparseMatrix P = dense_evaluation(s, 100, 7);
  const Eigen::MatrixXcd d = random_values(P.rows(), 5, 8);  // 10 real columns: two chunks
  const WeightedFit fits(P, S, true, /*iterative_from=*/s.num_vertices());
  ASSERT_TRUE(fits.iterative(Index(d.cols())));
  Eigen::VectorXd base = Eigen::VectorXd::LinSpaced(P.rows(), 0.01, 1.0);
  // The cross-validation's order: per weight, the three folds; then the full map.
  for (double w : {1.0, 0.1, 1e-3, 100.0}) {
    for (const Eigen::VectorXd& c : maps_detail::fold_weights(base))
      EXPECT_LT(relative_difference(fits.refit(c, base, w, d), reference_fit(P, S, c, w, d)), 1e-6) << "w = " << w;
    EXPECT_LT(relative_difference(fits.fit(base, w, d), reference_fit(P, S, base, w, d)), 1e-6) << "w = " << w;
  }
  EXPECT_EQ(fits.counters().factorizations, 0);
  EXPECT_EQ(fits.counters().fallbacks, 0);
  EXPECT_GT(fits.counters().dense_iterations, 0);
  // Asked again for the same system and data: the stored solution, no iterations.
  const int iterations = fits.counters().dense_iterations;
  const Eigen::MatrixXcd again = fits.fit(base, 100.0, d);
  EXPECT_EQ(fits.counters().dense_iterations, iterations);
  // Other data with the same system is solved anew.
  const Eigen::MatrixXcd other = random_values(P.rows(), 5, 9);
  EXPECT_LT(relative_difference(fits.fit(base, 100.0, other), reference_fit(P, S, base, 100.0, other)), 1e-6);
  EXPECT_GT(fits.counters().dense_iterations, iterations);
}

TEST(WeightedFit, SmallOrSparseMapsAreFactorized) {
  const Surface s = test::grid_torus(16, 8);
  const SparseMatrix S = maps_detail::smoothness_term(s, 1.0);
  EXPECT_FALSE(WeightedFit(dense_evaluation(s, 10, 1), S).iterative(2));  // below kIterativeFrom
  // A vertex without a sample: the fits there are set by the smoothness alone, badly conditioned for CG.
  EXPECT_FALSE(WeightedFit(random_evaluation(s, int(s.num_vertices()) / 2, 2), S, true, 0).iterative(2));
  EXPECT_TRUE(WeightedFit(dense_evaluation(s, 10, 1), S, true, 0).iterative(2));
  // Many fields on a mesh just above the size: the factorization serves them all more cheaply.
  const WeightedFit at_size(dense_evaluation(s, 10, 1), S, true, s.num_vertices());
  EXPECT_TRUE(at_size.iterative(11));
  EXPECT_FALSE(at_size.iterative(12));
}
