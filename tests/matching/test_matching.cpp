// Tests of the exact symplectic matching solver: brute force (genus 1, 2), planted instances, degenerate
// targets, non-canonical forms, exact lattice helpers and every bad-input path.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "homap/error.h"
#include "homap/matching.h"
#include "matching/lattice.h"

namespace homap {
namespace {
using matching_detail::i64;
using matching_detail::MatrixXl;

Eigen::MatrixXd random_spd(int n, double max_condition, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd X(n, n);
  for (int i = 0; i < X.size(); ++i) X(i) = normal(rng);
  Eigen::MatrixXd G = X * X.transpose() + Eigen::MatrixXd::Identity(n, n) * (n / max_condition + 0.3);
  return 0.5 * (G + G.transpose());
}

Eigen::MatrixXd random_target(int n, double range, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::MatrixXd C(n, n);
  for (int i = 0; i < C.size(); ++i) C(i) = u(rng);
  return C;
}

void expect_valid(const MatchingProblem& p, const MatchingResult& r) {
  ASSERT_TRUE(is_symplectic(r.cohomology_map, p.omega_a, p.omega_b));
  const Eigen::Index n = p.gram.rows();
  // homology_map = M̄^{-T}: M̄ᵀ·homology = I exactly.
  EXPECT_EQ(MatrixXi(r.cohomology_map.transpose() * r.homology_map), MatrixXi::Identity(n, n));
  EXPECT_TRUE(is_symplectic(MatrixXi(r.homology_map.transpose()), p.omega_b, p.omega_a));
  EXPECT_NEAR(r.objective, matching_objective(p, r.cohomology_map), 1e-9 * (1 + r.objective));
  EXPECT_LE(r.lower_bound, r.objective + 1e-9);
  if (r.status == MatchingStatus::Optimal) {
    EXPECT_NEAR(r.lower_bound, r.objective, 1e-9 * (1 + r.objective));
  }
  if (r.runner_up) {
    EXPECT_TRUE(is_symplectic(*r.runner_up, p.omega_a, p.omega_b));
    EXPECT_NE(*r.runner_up, r.cohomology_map);
    EXPECT_NEAR(r.runner_up_objective, matching_objective(p, *r.runner_up), 1e-9 * (1 + r.runner_up_objective));
    EXPECT_GE(r.runner_up_objective, r.objective - 1e-9);
  }
}

// ---- exact helpers ------------------------------------------------------------------------------------------

TEST(MatchingLattice, UnimodularInverseIsExact) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const auto inst = planted_matching_instance(1 + trial % 6, 0.0, 10, false, trial);
    const MatrixXl A = inst.problem.omega_a.cast<i64>();
    const auto inv = matching_detail::unimodular_inverse(A);
    ASSERT_TRUE(inv);
    EXPECT_EQ(matching_detail::multiply(*inv, A), MatrixXl::Identity(A.rows(), A.cols()));
  }
  MatrixXl twice = MatrixXl::Identity(3, 3);
  twice(1, 1) = 2;
  EXPECT_FALSE(matching_detail::unimodular_inverse(twice));
  EXPECT_FALSE(matching_detail::unimodular_inverse(MatrixXl::Zero(2, 2)));
  MatrixXl singular(2, 2);
  singular << 2, 4, 1, 2;
  EXPECT_FALSE(matching_detail::unimodular_inverse(singular));
}

TEST(MatchingLattice, LllKeepsTheLatticeAndEnumerationIsComplete) {
  std::mt19937_64 rng(2);
  const int n = 4;
  const Eigen::MatrixXd G = random_spd(n, 50, rng);
  MatrixXl B(n, 3);
  B << 7, 3, 1, -2, 5, 4, 1, 1, 9, 0, -3, 2;
  MatrixXl R = B;
  matching_detail::lll_reduce(R, G);
  // Same lattice: R = B X and B = R Y with integer X, Y (check via exact inverse on a completed basis is
  // overkill; compare Gram determinants and integrality of the coefficients instead).
  const Eigen::MatrixXd Bd = B.cast<double>(), Rd = R.cast<double>();
  const Eigen::MatrixXd X = (Bd.transpose() * Bd).ldlt().solve(Bd.transpose() * Rd);
  for (int i = 0; i < X.size(); ++i) EXPECT_NEAR(X(i), std::round(X(i)), 1e-6);
  EXPECT_NEAR(std::abs(X.determinant()), 1.0, 1e-6);
  // Enumerate the ball (y−y*)ᵀQ(y−y*) <= rad by brute force over a box and compare counts.
  const Eigen::MatrixXd Q = Rd.transpose() * G * Rd;
  const Eigen::MatrixXd U = Q.llt().matrixU();
  Eigen::VectorXd ystar(3);
  ystar << 0.3, -1.2, 0.7;
  const double rad = 3 * Q.diagonal().maxCoeff();
  const Eigen::MatrixXd Qinv = Q.inverse();
  for (int i = 0; i < 3; ++i) ASSERT_LT(std::sqrt(rad * Qinv(i, i)) + std::abs(ystar(i)), 39);  // box covers ball
  long long count = 0;
  ASSERT_TRUE(matching_detail::enumerate_ball(U, ystar, rad, 1 << 20, [&](const std::vector<i64>&) { ++count; }));
  long long brute = 0;
  for (int a = -40; a <= 40; ++a)
    for (int b = -40; b <= 40; ++b)
      for (int c = -40; c <= 40; ++c) {
        Eigen::Vector3d y(a, b, c);
        if ((y - ystar).dot(Q * (y - ystar)) <= rad) ++brute;
      }
  EXPECT_EQ(count, brute);
  EXPECT_GT(count, 0);
}

// ---- brute force ------------------------------------------------------------------------------------------

TEST(Matching, Genus1AgreesWithBruteForceOverBox) {
  std::mt19937_64 rng(11);
  const MatrixXi J = canonical_symplectic_form(1);
  // All SL(2, Z) matrices with entries in [-5, 5].
  std::vector<MatrixXi> all;
  for (int a = -5; a <= 5; ++a)
    for (int b = -5; b <= 5; ++b)
      for (int c = -5; c <= 5; ++c)
        for (int d = -5; d <= 5; ++d)
          if (a * d - b * c == 1) {
            MatrixXi M(2, 2);
            M << a, b, c, d;
            all.push_back(M);
          }
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    MatchingProblem p{random_spd(2, 20, rng), random_target(2, 2.0, rng), J, J};
    if (trial % 3 == 1) p.omega_a = -J, p.omega_b = -J;  // the only other unimodular form in size 2
    const MatchingResult r = solve_symplectic_matching(p, {});
    expect_valid(p, r);
    ASSERT_EQ(r.status, MatchingStatus::Optimal);
    double best = INFINITY, second = INFINITY;
    for (const MatrixXi& M : all) {
      const double f = matching_objective(p, M);
      if (f < best) {
        second = best;
        best = f;
      } else if (f < second) {
        second = f;
      }
    }
    const auto in_box = [](const MatrixXi& M) { return M.cwiseAbs().maxCoeff() <= 5; };
    EXPECT_LE(r.objective, best + 1e-9);
    if (!in_box(r.cohomology_map)) continue;
    EXPECT_NEAR(r.objective, best, 1e-9 * (1 + best));
    if (r.runner_up && in_box(*r.runner_up)) {
      EXPECT_NEAR(r.runner_up_objective, second, 1e-9 * (1 + second));
      ++compared;
    } else if (!r.runner_up) {
      EXPECT_TRUE(r.runner_up_proven);
      EXPECT_GE(second, r.objective + 4.0 * r.unit - 1e-9);  // none within the gap
    }
  }
  EXPECT_GT(compared, 250);
}

/// All feasible M with objective <= bound, by plain backtracking over the integer points of each column's
/// ellipsoid (z − c_j)ᵀ G (z − c_j) <= bound (independent of the solver's lattice machinery).
std::vector<std::pair<double, MatrixXi>> exhaustive(const MatchingProblem& p, double bound) {
  const int n = static_cast<int>(p.gram.rows());
  const Eigen::MatrixXd Ginv = p.gram.inverse();
  const Eigen::MatrixXd K = p.omega_b.cast<double>().inverse(), T = p.omega_a.cast<double>().inverse();
  std::vector<std::vector<Eigen::VectorXi>> cols(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXi lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      const double w = std::sqrt(bound * Ginv(i, i));
      lo(i) = static_cast<int>(std::ceil(p.target(i, j) - w));
      hi(i) = static_cast<int>(std::floor(p.target(i, j) + w));
    }
    Eigen::VectorXi z = lo;
    for (;;) {
      const Eigen::VectorXd r = z.cast<double>() - p.target.col(j);
      if (r.dot(p.gram * r) <= bound) cols[j].push_back(z);
      int i = 0;
      while (i < n && ++z(i) > hi(i)) z(i) = lo(i), ++i;
      if (i == n) break;
    }
  }
  std::vector<std::pair<double, MatrixXi>> found;
  MatrixXi M(n, n);
  std::function<void(int, double)> rec = [&](int j, double cost) {
    if (cost > bound) return;
    if (j == n) {
      found.emplace_back(cost, M);
      return;
    }
    for (const auto& z : cols[j]) {
      bool ok = true;
      for (int i = 0; i < j && ok; ++i)
        ok = std::lround(M.col(i).cast<double>().dot(K * z.cast<double>())) == std::lround(T(i, j));
      if (!ok) continue;
      M.col(j) = z;
      const Eigen::VectorXd r = z.cast<double>() - p.target.col(j);
      rec(j + 1, cost + r.dot(p.gram * r));
    }
  };
  rec(0, 0);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return found;
}

TEST(Matching, Genus2AgreesWithExhaustiveSearchWithinProvenRadius) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    auto inst = planted_matching_instance(2, trial % 2 ? 0.3 : 0.6, 5, trial % 3 == 0, 100 + trial);
    MatchingProblem& p = inst.problem;
    if (trial % 5 == 4) p.target = random_target(4, 1.5, rng);
    const MatchingResult r = solve_symplectic_matching(p, {});
    expect_valid(p, r);
    ASSERT_EQ(r.status, MatchingStatus::Optimal);
    // Every column of any M with objective <= U lies in its ellipsoid of radius U, so this is exhaustive.
    const double U = r.runner_up ? r.runner_up_objective : r.objective + 4.0 * r.unit;
    const auto all = exhaustive(p, U + 1e-9);
    ASSERT_GE(all.size(), 1u);
    EXPECT_NEAR(all[0].first, r.objective, 1e-9 * (1 + r.objective));
    if (r.runner_up) {
      ASSERT_GE(all.size(), 2u);
      EXPECT_NEAR(all[1].first, r.runner_up_objective, 1e-9 * (1 + r.runner_up_objective));
    } else {
      EXPECT_EQ(all.size(), 1u);  // nothing else within best + gap
    }
  }
}

// ---- planted ----------------------------------------------------------------------------------------------

TEST(Matching, PlantedInstancesReturnThePlantedMatrix) {
  for (int g = 1; g <= 12; ++g)
    for (double sigma : {0.05, 0.2}) {
      const auto inst = planted_matching_instance(g, sigma, 30, g % 2 == 0, 1000 * g + int(sigma * 100));
      ASSERT_TRUE(is_symplectic(inst.planted, inst.problem.omega_a, inst.problem.omega_b));
      MatchingOptions options;
      options.runner_up_time_limit = 0.1;
      const MatchingResult r = solve_symplectic_matching(inst.problem, options);
      expect_valid(inst.problem, r);
      EXPECT_EQ(r.status, MatchingStatus::Optimal) << "g=" << g << " sigma=" << sigma;
      EXPECT_EQ(r.cohomology_map, inst.planted) << "g=" << g << " sigma=" << sigma;
    }
}

TEST(Matching, NoiselessFirstIncumbentIsOptimal) {
  for (int g = 1; g <= 10; ++g) {
    const auto inst = planted_matching_instance(g, 0.0, 50, g % 2 == 1, 77 + g);
    MatchingOptions options;
    options.runner_up_time_limit = 0.1;
    const MatchingResult r = solve_symplectic_matching(inst.problem, options);
    expect_valid(inst.problem, r);
    EXPECT_EQ(r.cohomology_map, inst.planted);
    EXPECT_NEAR(r.objective, 0.0, 1e-9);
    EXPECT_NEAR(r.first_incumbent_objective, 0.0, 1e-9);
    EXPECT_EQ(r.status, MatchingStatus::Optimal);
  }
}

// ---- degenerate -------------------------------------------------------------------------------------------

TEST(Matching, DegenerateTargetsGiveValidAnswers) {
  std::mt19937_64 rng(13);
  for (int g = 1; g <= 6; ++g)
    for (int kind = 0; kind < 3; ++kind) {
      auto inst = planted_matching_instance(g, 0.1, 20, kind != 1, 500 + 10 * g + kind);
      MatchingProblem& p = inst.problem;
      const int n = 2 * g;
      if (kind == 0) p.target.setZero();
      if (kind == 1) p.target.col(0).setZero(), p.target.col(n - 1).setZero();
      if (kind == 2) p.target = random_target(n, 3.0, rng);
      MatchingOptions options;
      options.time_limit = 0.3;
      const MatchingResult r = solve_symplectic_matching(p, options);
      expect_valid(p, r);
      if (r.status == MatchingStatus::TimeLimit) {
        EXPECT_LT(r.lower_bound, r.objective + 1e-9);
      }
    }
}

TEST(Matching, TimeLimitZeroStillReturnsAVerifiedMatrix) {
  const auto inst = planted_matching_instance(8, 1.0, 100, false, 9);
  MatchingOptions options;
  options.time_limit = 0;
  const MatchingResult r = solve_symplectic_matching(inst.problem, options);
  expect_valid(inst.problem, r);
}

TEST(MatchingLattice, SymplecticBasisReducesToCanonicalForm) {
  // U Ω Uᵀ = J exactly, with U unimodular, for J itself and for random congruent forms Vᵀ J V.
  std::mt19937_64 rng(41);
  std::uniform_int_distribution<int> coef(-2, 2), pick(0, 1 << 20);
  for (int g = 1; g <= 8; ++g) {
    const int n = 2 * g;
    const MatrixXl J = canonical_symplectic_form(g).cast<i64>();
    for (int trial = 0; trial < 5; ++trial) {
      MatrixXl V = MatrixXl::Identity(n, n);  // random unimodular: a product of elementary operations
      for (int step = 0; trial > 0 && step < 3 * n; ++step) {
        const int i = pick(rng) % n, j = pick(rng) % n;
        if (i != j) V.row(i) += coef(rng) * V.row(j);
      }
      const MatrixXl omega = matching_detail::multiply(matching_detail::multiply(V.transpose(), J), V);
      const MatrixXl U = matching_detail::symplectic_basis(omega);
      EXPECT_EQ(matching_detail::multiply(matching_detail::multiply(U, omega), MatrixXl(U.transpose())), J)
          << "g=" << g << " trial=" << trial;
    }
  }
  MatrixXl singular = MatrixXl::Zero(2, 2);
  EXPECT_THROW(matching_detail::symplectic_basis(singular), NumericalError);
  MatrixXl twice = 2 * canonical_symplectic_form(1).cast<i64>();
  EXPECT_THROW(matching_detail::symplectic_basis(twice), NumericalError);
}

// Short and zero time limits on hard instances: a verified feasible matrix, a certified bound, no throw.
// The elapsed bound only checks that the call returns at all (timing belongs in bench_matching).
void expect_prompt_valid_answer(const MatchingProblem& p, double time_limit, bool runner_up) {
  MatchingOptions options;
  options.time_limit = time_limit;
  options.runner_up = runner_up;
  const auto start = std::chrono::steady_clock::now();
  MatchingResult r;
  ASSERT_NO_THROW(r = solve_symplectic_matching(p, options)) << "time limit " << time_limit;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(elapsed, 5.0) << "time limit " << time_limit;
  expect_valid(p, r);
  EXPECT_TRUE(std::isfinite(r.objective));
  EXPECT_GE(r.lower_bound, 0.0);
  EXPECT_LE(r.lower_bound, r.objective + 1e-9);
  EXPECT_LE(r.objective, r.first_incumbent_objective + 1e-9);
  if (time_limit == 0) {
    EXPECT_EQ(r.status, MatchingStatus::TimeLimit);
  }
}

TEST(Matching, ShortTimeLimitsOnHardInstancesReturnVerifiedMatrices) {
  for (bool canonical : {true, false}) {
    const auto hard = planted_matching_instance(8, 1.0, 100, canonical, 2024);
    auto degenerate = planted_matching_instance(6, 0.1, 30, canonical, 2025);
    degenerate.problem.target.setZero();
    for (double limit : {0.05, 0.0})
      for (bool runner_up : {true, false}) {
        expect_prompt_valid_answer(hard.problem, limit, runner_up);
        expect_prompt_valid_answer(degenerate.problem, limit, runner_up);
      }
  }
}

TEST(Matching, ProgressCallbackAndDeterminism) {
  const auto inst = planted_matching_instance(4, 0.3, 30, true, 3);
  int calls = 0;
  MatchingOptions options;
  options.progress = [&](double, double best, double lower, long long) {
    ++calls;
    EXPECT_LE(lower, best + 1e-9);
  };
  const MatchingResult a = solve_symplectic_matching(inst.problem, options);
  const MatchingResult b = solve_symplectic_matching(inst.problem, {});
  EXPECT_GT(calls, 0);
  EXPECT_EQ(a.cohomology_map, b.cohomology_map);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.objective, b.objective);
  ASSERT_EQ(a.runner_up.has_value(), b.runner_up.has_value());
  if (a.runner_up) {
    EXPECT_EQ(*a.runner_up, *b.runner_up);
  }
}

TEST(Matching, RunnerUpOffProvesOnlyTheOptimum) {
  const auto inst = planted_matching_instance(3, 0.2, 30, false, 4);
  MatchingOptions options;
  options.runner_up = false;
  const MatchingResult r = solve_symplectic_matching(inst.problem, options);
  expect_valid(inst.problem, r);
  EXPECT_EQ(r.status, MatchingStatus::Optimal);
  const MatchingResult full = solve_symplectic_matching(inst.problem, {});
  EXPECT_EQ(full.cohomology_map, r.cohomology_map);
}

TEST(Matching, GenusZeroIsTrivial) {
  const MatchingResult r = solve_symplectic_matching(MatchingProblem{}, {});
  EXPECT_EQ(r.cohomology_map.size(), 0);
  EXPECT_EQ(r.status, MatchingStatus::Optimal);
}

// ---- bad input --------------------------------------------------------------------------------------------

MatchingProblem good(int g = 2) { return planted_matching_instance(g, 0.1, 10, true, 1).problem; }

TEST(MatchingInput, RejectsWrongShapes) {
  MatchingProblem p = good();
  p.target = Eigen::MatrixXd::Zero(4, 3);
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.gram = Eigen::MatrixXd::Identity(3, 3);
  p.target = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(solve_symplectic_matching(p), InputError);  // odd size
  p = good();
  p.gram = Eigen::MatrixXd::Identity(4, 2);
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.omega_a = canonical_symplectic_form(1);
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
}

TEST(MatchingInput, RejectsBadGram) {
  MatchingProblem p = good();
  p.gram(0, 1) += 0.5;  // not symmetric
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.gram = -Eigen::MatrixXd::Identity(4, 4);
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.gram(3, 3) = 0;
  p.gram.row(3).setZero();
  p.gram.col(3).setZero();
  EXPECT_THROW(solve_symplectic_matching(p), InputError);  // singular
  p = good();
  p.gram(1, 1) = NAN;
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
}

TEST(MatchingInput, RejectsNonFiniteTarget) {
  MatchingProblem p = good();
  p.target(2, 1) = INFINITY;
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p.target(2, 1) = NAN;
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
}

TEST(MatchingInput, RejectsBadOmega) {
  MatchingProblem p = good();
  p.omega_a(0, 2) = 2;  // not antisymmetric
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.omega_b *= 2;  // antisymmetric, det 16
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.omega_a.setZero();
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  p = good();
  p.omega_b(0, 0) = 1;  // nonzero diagonal
  EXPECT_THROW(solve_symplectic_matching(p), InputError);
  try {
    p = good();
    p.omega_b *= 3;
    solve_symplectic_matching(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("omega_b"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unimodular"), std::string::npos);
  }
}

TEST(MatchingInput, ObjectiveAndSymplecticHelpers) {
  const auto inst = planted_matching_instance(2, 0.0, 10, false, 5);
  EXPECT_TRUE(is_symplectic(inst.planted, inst.problem.omega_a, inst.problem.omega_b));
  MatrixXi twice = 2 * inst.planted;
  EXPECT_FALSE(is_symplectic(twice, inst.problem.omega_a, inst.problem.omega_b));
  EXPECT_FALSE(is_symplectic(MatrixXi::Identity(2, 2), inst.problem.omega_a, inst.problem.omega_b));
  EXPECT_NEAR(matching_objective(inst.problem, inst.planted), 0.0, 1e-12);
  // One unit step in column 0: objective is exactly G(0, 0).
  MatrixXi shifted = inst.planted;
  shifted(0, 0) += 1;
  EXPECT_NEAR(matching_objective(inst.problem, shifted), inst.problem.gram(0, 0), 1e-9);
  EXPECT_THROW(matching_objective(inst.problem, MatrixXi::Zero(3, 3)), InputError);
}

}  // namespace
}  // namespace homap
