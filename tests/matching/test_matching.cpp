// Tests of the exact symplectic matching solver: brute force (genus 1, 2), planted instances, degenerate
// targets, non-canonical forms, exact lattice helpers and every bad-input path.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "homap/error.h"
#include "homap/matching.h"
#include "homap/testing.h"
#include "matching/assignment.h"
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
  ASSERT_TRUE(matching_detail::enumerate_ball(U, ystar, rad, 1 << 20, [&](const std::vector<i64>& y, double q) {
    const Eigen::Vector3d v(static_cast<double>(y[0]) - ystar(0), static_cast<double>(y[1]) - ystar(1),
                            static_cast<double>(y[2]) - ystar(2));
    EXPECT_NEAR(q, v.dot(Q * v), 1e-9 * (1 + rad));  // the reported squared distance
    ++count;
  }));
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
      if (kind == 0) {
        std::vector<int> all(n);
        std::iota(all.begin(), all.end(), 0);
        EXPECT_EQ(r.uninformative_columns, all);
      }
      if (kind == 1) {
        EXPECT_EQ(r.uninformative_columns, (std::vector<int>{0, n - 1}));
      }
    }
}

TEST(Matching, UninformativeColumnsAreThoseNearestToZero) {
  // G = I: the origin is nearest iff every |c_i| <= 1/2 (a tie counts as uninformative).
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(4, 4);
  Eigen::MatrixXd C = Eigen::MatrixXd::Identity(4, 4);
  C.col(1) << 0.49, -0.3, 0.1, 0.0;
  C.col(2) << 0.51, 0.0, 0.0, 0.0;
  C.col(3) << 0.5, 0.0, 0.0, 0.0;
  EXPECT_EQ(uninformative_columns(I, C), (std::vector<int>{1, 3}));
  // The metric decides, not rounding: c = (0.45, 0.45) rounds to 0, and 0 is nearest for G = I, but for the
  // sheared G = [[1, 0.9], [0.9, 1]] the point (1, 0) is nearer (0.0595 against 0.7695).
  Eigen::MatrixXd sheared(2, 2);
  sheared << 1, 0.9, 0.9, 1;
  const Eigen::MatrixXd c2 = Eigen::MatrixXd::Constant(2, 2, 0.45);
  EXPECT_TRUE(uninformative_columns(sheared, c2).empty());
  EXPECT_EQ(uninformative_columns(Eigen::MatrixXd::Identity(2, 2), c2), (std::vector<int>{0, 1}));
  // Planted instances with little noise: every column informative.
  for (int g = 1; g <= 8; ++g) {
    const auto inst = planted_matching_instance(g, 0.1, 50, g % 2 == 0, 40 + g);
    EXPECT_TRUE(uninformative_columns(inst.problem.gram, inst.problem.target).empty()) << "g = " << g;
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

// Non-canonical forms at genus 16 with zeroed target columns drive incumbents to large entries; a heuristic or
// search step that would leave the exact 2^31 entry range must end that step, not the solve (this instance,
// the benchmark's "g = 16, degen" cell, once threw from the neighbourhood search).
TEST(Matching, LargeEntriesEndAStepNotTheSolve) {
  const auto inst = benchmark_matching_instance(16, -1, 1);
  expect_prompt_valid_answer(inst.problem, 1.0, true);
}

// The benchmark's instances: reproducible, planted matrix symplectic, "degen" (σ < 0) zeroes max(1, g/2)
// columns of a σ = 0.1 target; negative indices are refused.
TEST(Matching, BenchmarkInstancesAreReproducible) {
  for (int genus : {1, 4, 12}) {
    const auto a = benchmark_matching_instance(genus, 0.4, 2), b = benchmark_matching_instance(genus, 0.4, 2);
    EXPECT_EQ(a.problem.target, b.problem.target);
    EXPECT_EQ(a.problem.gram, b.problem.gram);
    EXPECT_TRUE(is_symplectic(a.planted, a.problem.omega_a, a.problem.omega_b));
    EXPECT_EQ(a.problem.omega_a, canonical_symplectic_form(genus));  // even index: canonical forms
    const auto degen = benchmark_matching_instance(genus, -1, 1);
    int zero = 0;
    for (int j = 0; j < 2 * genus; ++j) zero += degen.problem.target.col(j).isZero();
    EXPECT_EQ(zero, std::max(1, genus / 2));
  }
  EXPECT_THROW(benchmark_matching_instance(2, 0.1, -1), InputError);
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

// A hard instance (root gap > s, proof after thousands of nodes) runs the beam and neighbourhood heuristics from
// inside the search; they are triggered by node counts, so two runs take the same path.
TEST(Matching, HeuristicsKeepHardProofsReproducible) {
  const auto inst = benchmark_matching_instance(3, 0.6, 0);  // the benchmark's g = 3, σ = 0.6, first instance
  MatchingOptions options;
  options.time_limit = 30;
  options.runner_up = false;
  const MatchingResult a = solve_symplectic_matching(inst.problem, options);
  const MatchingResult b = solve_symplectic_matching(inst.problem, options);
  ASSERT_EQ(a.status, MatchingStatus::Optimal);
  EXPECT_GT(a.nodes, 500);  // past the first heuristics pause (500 units of effort, at least as many nodes)
  EXPECT_GT(a.first_incumbent_objective, a.objective + a.unit);  // a hard instance: the dive was far off
  EXPECT_EQ(a.cohomology_map, b.cohomology_map);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_LE(a.objective, matching_objective(inst.problem, inst.planted) + 1e-9);
}

// The root's subtrees are searched on several threads, each from the incumbents committed in subtree order, so
// the thread count changes the time only: same tree (node count), optimum and runner-up for 1, 2 and 3 threads,
// on a hard instance (incumbent improvements during the search, heuristics pauses between commits) and on a
// non-canonical one.
TEST(Matching, ThreadCountDoesNotChangeTheSearch) {
  const PlantedMatching instances[] = {benchmark_matching_instance(3, 0.6, 0),  // the benchmark's g = 3, σ = 0.6
                                       planted_matching_instance(4, 0.3, 30, false, 5)};
  for (const auto& inst : instances) {
    std::vector<MatchingResult> results;
    for (int threads : {1, 2, 3}) {
      MatchingOptions options;
      options.time_limit = 30;
      options.threads = threads;
      results.push_back(solve_symplectic_matching(inst.problem, options));
      expect_valid(inst.problem, results.back());
      ASSERT_EQ(results.back().status, MatchingStatus::Optimal) << threads << " threads";
    }
    for (size_t t = 1; t < results.size(); ++t) {
      EXPECT_EQ(results[t].nodes, results[0].nodes) << t + 1 << " threads";
      EXPECT_EQ(results[t].cohomology_map, results[0].cohomology_map);
      EXPECT_EQ(results[t].objective, results[0].objective);
      EXPECT_EQ(results[t].runner_up_proven, results[0].runner_up_proven);
      ASSERT_EQ(results[t].runner_up.has_value(), results[0].runner_up.has_value());
      if (results[0].runner_up) {
        EXPECT_EQ(*results[t].runner_up, *results[0].runner_up);
      }
    }
  }
}

TEST(MatchingInput, RejectsNegativeThreadCount) {
  const auto inst = planted_matching_instance(2, 0.1, 10, true, 1);
  MatchingOptions options;
  options.threads = -1;
  EXPECT_THROW(solve_symplectic_matching(inst.problem, options), InputError);
  options.threads = MatchingOptions::kMaxThreads + 1;
  EXPECT_THROW(solve_symplectic_matching(inst.problem, options), InputError);
  options.threads = MatchingOptions::kMaxThreads;  // accepted (at most one thread per root subtree is started)
  expect_valid(inst.problem, solve_symplectic_matching(inst.problem, options));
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

// A cutoff above the optimum changes nothing (the optimum is below it, so it is found and proven as without);
// one below the optimum stops the search with a certified bound at or past the cutoff and a verified matrix.
TEST(Matching, CutoffAboveTheOptimumKeepsTheAnswerBelowItStopsWithACertifiedBound) {
  for (int g : {2, 3, 5})
    for (double sigma : {0.1, 0.3}) {
      const auto inst = planted_matching_instance(g, sigma, 30, g % 2 == 0, 500 + g);
      MatchingOptions plain;
      plain.runner_up = false;
      const MatchingResult full = solve_symplectic_matching(inst.problem, plain);
      ASSERT_EQ(full.status, MatchingStatus::Optimal);
      MatchingOptions above = plain;
      above.cutoff = full.objective + 0.5 * full.unit;
      const MatchingResult a = solve_symplectic_matching(inst.problem, above);
      expect_valid(inst.problem, a);
      EXPECT_EQ(a.status, MatchingStatus::Optimal) << "g=" << g << " sigma=" << sigma;
      EXPECT_EQ(a.cohomology_map, full.cohomology_map);
      EXPECT_DOUBLE_EQ(a.objective, full.objective);
      for (double fraction : {0.0, 0.5}) {
        MatchingOptions below = plain;
        below.cutoff = fraction * full.objective;
        const MatchingResult b = solve_symplectic_matching(inst.problem, below);
        expect_valid(inst.problem, b);
        EXPECT_LE(b.lower_bound, full.objective + 1e-9);  // still a valid bound
        EXPECT_GE(b.objective, full.objective - 1e-9);
        if (b.status == MatchingStatus::Cutoff) EXPECT_GE(b.lower_bound, below.cutoff);
        else EXPECT_EQ(b.status, MatchingStatus::Optimal) << "g=" << g << " sigma=" << sigma;
      }
    }
  // A noiseless target is exactly the planted (preserving) matrix, so every other integer matrix costs at least
  // λ_min(G), and no matrix of the reversed forms is below λ_min / 2: that cutoff must end the reversed solve
  // with the bound certified past it (the orientation check's case).
  const auto inst = planted_matching_instance(6, 0.0, 50, false, 9);
  MatchingProblem reversed = inst.problem;
  reversed.omega_a = -inst.problem.omega_a;
  const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(inst.problem.gram).eigenvalues()(0);
  MatchingOptions options;
  options.runner_up = false;
  options.cutoff = 0.5 * lowest;
  const MatchingResult r = solve_symplectic_matching(reversed, options);
  expect_valid(reversed, r);
  ASSERT_EQ(r.status, MatchingStatus::Cutoff);
  EXPECT_GE(r.lower_bound, options.cutoff);
  EXPECT_GT(r.objective, options.cutoff);
  EXPECT_EQ(to_string(r.status), "cutoff");
}

TEST(MatchingInput, RejectsNanCutoff) {
  const auto inst = planted_matching_instance(2, 0.1, 30, false, 1);
  MatchingOptions options;
  options.cutoff = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_symplectic_matching(inst.problem, options), InputError);
}

// Near the optimum of a low-noise instance every column takes its cheapest point, so "the column of least
// excess" is a tie among all of them; the runner-up search (threshold optimum + 4s) must not branch on each
// tied column again (the first version of the excess split needed 56k nodes here instead of about 100).
TEST(Matching, RunnerUpSearchOnLowNoiseStaysSmall) {
  for (int g : {4, 6}) {
    const auto inst = planted_matching_instance(g, 0.05, 30, g == 4, 11);
    const MatchingResult r = solve_symplectic_matching(inst.problem, {});
    expect_valid(inst.problem, r);
    EXPECT_EQ(r.status, MatchingStatus::Optimal);
    EXPECT_TRUE(r.runner_up_proven);
    EXPECT_LT(r.nodes, 2000) << "genus " << g;
  }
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

TEST(MatchingInput, MessagesSayWhatIsWrong) {
  auto message = [](const MatchingProblem& p) -> std::string {
    MatchingOptions quick;
    quick.time_limit = 2;
    try {
      solve_symplectic_matching(p, quick);
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  MatchingProblem p = good();
  p.target(0, 0) = 1e15;  // beyond the lattice arithmetic: was "coset offset out of range" (exit 3)
  EXPECT_NE(message(p).find("target entry (0, 0) = 1e+15 is beyond the supported ±1e+06"), std::string::npos)
      << message(p);
  p = good();
  p.target(0, 0) = 1e6;
  EXPECT_EQ(message(p), "accepted");
  p = good();
  p.gram = Eigen::MatrixXd::Identity(4, 4);
  p.gram(0, 0) = 1e12;  // was "not positive definite (smallest eigenvalue 1.000000)"
  EXPECT_NE(message(p).find("too ill-conditioned: eigenvalues from 1 to 1e+12"), std::string::npos) << message(p);
  p.gram(0, 0) = -3;
  EXPECT_NE(message(p).find("not positive definite (smallest eigenvalue -3)"), std::string::npos) << message(p);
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

TEST(Matching, OneColumnMovesThatKeepTheConstraintAreTwistsAlongMOmegaE) {
  // docs/confidence.md ("Why 90 %"): with the other columns fixed, M̄ + w e_jᵀ is symplectic iff w is a multiple
  // of u = M̄ Ω_A e_j, so a lost column's alternatives are m_j + t u and the data alone must pick t. Brute force over
  // a box of w, on canonical and non-canonical forms, genus 2 and 3.
  for (const auto& [g, box] : {std::pair{2, 2}, std::pair{3, 1}})
    for (bool noncanonical : {false, true}) {
      const auto inst = planted_matching_instance(g, 0.0, 10, noncanonical, 7 + g);
      const MatrixXi& M = inst.planted;
      const Eigen::Index n = M.cols();
      ASSERT_TRUE(is_symplectic(M, inst.problem.omega_a, inst.problem.omega_b));
      for (Eigen::Index j = 0; j < n; ++j) {
        const Eigen::VectorXi u = M * inst.problem.omega_a.col(j);
        int moves = 0;
        Eigen::VectorXi w = Eigen::VectorXi::Constant(n, -box);
        for (;;) {
          MatrixXi moved = M;
          moved.col(j) += w;
          const bool parallel = (u * w.transpose() - w * u.transpose()).isZero();
          EXPECT_EQ(is_symplectic(moved, inst.problem.omega_a, inst.problem.omega_b), parallel)
              << "g " << g << " column " << j << " w " << w.transpose();
          moves += parallel && !w.isZero();
          Eigen::Index i = 0;  // next w in the box
          while (i < n && w(i) == box) w(i++) = -box;
          if (i == n) break;
          ++w(i);
        }
        // u is primitive (M̄ and Ω_A are unimodular): the box holds exactly t u for 0 < |t| <= box / max |u_i|.
        EXPECT_EQ(moves, 2 * (box / u.cwiseAbs().maxCoeff())) << "g " << g << " column " << j;
      }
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

// ---- pair bound, closest point, invariants of the search ------------------------------------------------------

namespace homap {
namespace {

TEST(MatchingLattice, MaxDerangementAgreesWithBruteForce) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-3, 5);
  for (int r = 2; r <= 7; ++r)
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd P(r, r);
      for (int i = 0; i < P.size(); ++i) P(i) = u(rng);
      if (trial % 2) P = (0.5 * (P + P.transpose())).eval();  // the solver's case: symmetric
      std::vector<int> s(r);
      std::iota(s.begin(), s.end(), 0);
      double brute = -std::numeric_limits<double>::infinity();
      do {
        bool fixed = false;
        double w = 0;
        for (int i = 0; i < r; ++i) fixed |= s[i] == i, w += P(i, s[i]);
        if (!fixed) brute = std::max(brute, w);
      } while (std::next_permutation(s.begin(), s.end()));
      std::vector<int> sigma;
      const double got = matching_detail::max_derangement_weight(P, &sigma);
      EXPECT_NEAR(got, brute, 1e-9) << "r = " << r;
      double w = 0;
      for (int i = 0; i < r; ++i) {
        EXPECT_NE(sigma[i], i);
        w += P(i, sigma[i]);
      }
      EXPECT_DOUBLE_EQ(w, got);
    }
  EXPECT_THROW(matching_detail::max_derangement_weight(Eigen::MatrixXd::Zero(1, 1)), NumericalError);
}

TEST(MatchingLattice, ClosestAcceptedPointAgreesWithBallEnumeration) {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 1 + trial % 4;
    const Eigen::MatrixXd Q = random_spd(d, 30, rng);
    const Eigen::MatrixXd R = Q.llt().matrixU();
    Eigen::VectorXd ystar(d);
    for (int i = 0; i < d; ++i) ystar(i) = u(rng);
    // Accept only points with an odd coordinate sum and not the origin: the nearest point is often rejected.
    auto accept = [](const std::vector<i64>& y) {
      i64 sum = 0;
      bool zero = true;
      for (i64 v : y) sum += v, zero &= v == 0;
      return !zero && (sum % 2 != 0);
    };
    std::vector<i64> best;
    const double got = matching_detail::closest_point(R, ystar, std::numeric_limits<double>::infinity(), 1 << 22,
                                                      accept, best);
    double brute = std::numeric_limits<double>::infinity();
    const double ball = 4 * Q.trace() + 50;
    ASSERT_TRUE(matching_detail::enumerate_ball(R, ystar, ball, 1 << 24, [&](const std::vector<i64>& y, double) {
      if (!accept(y)) return;
      Eigen::VectorXd v(d);
      for (int i = 0; i < d; ++i) v(i) = static_cast<double>(y[i]) - ystar(i);
      brute = std::min(brute, v.dot(Q * v));
    }));
    ASSERT_TRUE(std::isfinite(brute));
    EXPECT_NEAR(got, brute, 1e-9 * (1 + brute));
    ASSERT_TRUE(accept(best));
    // A radius below the optimum finds nothing; an exhausted visit budget says so (NaN).
    EXPECT_TRUE(std::isinf(matching_detail::closest_point(R, ystar, 0.999 * brute, 1 << 22, accept, best)));
    EXPECT_TRUE(std::isnan(matching_detail::closest_point(R, ystar, std::numeric_limits<double>::infinity(), 0,
                                                          accept, best)));
  }
}

// The optimum does not depend on the bases the problem is written in, although every lattice, list, pair bound
// and heuristic path inside the solver does: rows changed by a unimodular W (G' = WᵀGW, C' = W⁻¹C,
// Ω_B' = W⁻¹Ω_B W^{-T}) and columns permuted (C' = CP, Ω_A' = PᵀΩ_A P) give the same proven objective.
TEST(Matching, ProvenOptimumIsInvariantUnderRowBasisChangeAndColumnPermutation) {
  int proven = 0;
  for (int k = 0; k < 6; ++k) {
    const double sigma = k < 3 ? 0.3 : 0.5;
    const auto inst = planted_matching_instance(3, sigma, 30, k % 2 == 0, 500 + k);
    const MatchingProblem& p = inst.problem;
    const int n = 6;
    MatchingOptions o;
    o.time_limit = 20;
    o.runner_up = false;
    const MatchingResult base = solve_symplectic_matching(p, o);
    expect_valid(p, base);
    if (base.status != MatchingStatus::Optimal) continue;
    ++proven;
    EXPECT_LE(base.objective, matching_objective(p, inst.planted) + 1e-9);

    const auto W = planted_matching_instance(3, 0.0, 10, false, 900 + k).problem.omega_a;  // Uᵀ J U: unimodular
    const MatrixXl Wl = W.cast<i64>();
    const MatrixXl Winv = *matching_detail::unimodular_inverse(Wl);
    MatchingProblem rows = p;
    rows.gram = W.cast<double>().transpose() * p.gram * W.cast<double>();
    rows.gram = (0.5 * (rows.gram + rows.gram.transpose())).eval();
    rows.target = Winv.cast<double>() * p.target;
    rows.omega_b = matching_detail::multiply(matching_detail::multiply(Winv, p.omega_b.cast<i64>()),
                                             MatrixXl(Winv.transpose()))
                       .cast<int>();
    const MatchingResult r1 = solve_symplectic_matching(rows, o);
    expect_valid(rows, r1);
    ASSERT_EQ(r1.status, MatchingStatus::Optimal);
    EXPECT_NEAR(r1.objective, base.objective, 1e-7 * (1 + base.objective));
    EXPECT_NEAR(matching_objective(p, MatrixXi(W * r1.cohomology_map)), base.objective, 1e-7 * (1 + base.objective));

    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937_64 rng(700 + k);
    std::shuffle(perm.begin(), perm.end(), rng);
    MatrixXi P = MatrixXi::Zero(n, n);
    for (int j = 0; j < n; ++j) P(perm[j], j) = 1;
    MatchingProblem cols = p;
    cols.target = p.target * P.cast<double>();
    cols.omega_a = P.transpose() * p.omega_a * P;
    const MatchingResult r2 = solve_symplectic_matching(cols, o);
    expect_valid(cols, r2);
    ASSERT_EQ(r2.status, MatchingStatus::Optimal);
    EXPECT_NEAR(r2.objective, base.objective, 1e-7 * (1 + base.objective));
  }
  EXPECT_GE(proven, 4);
}

}  // namespace
}  // namespace homap
