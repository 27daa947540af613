// Public API of the matching stage: input validation, exact verification of every returned matrix.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "homap/error.h"
#include "homap/limits.h"
#include "homap/matching.h"
#include "matching/lattice.h"
#include "matching/solver.h"

namespace homap {
namespace {
using namespace matching_detail;

std::string shape(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + "x" + std::to_string(c); }

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

MatrixXl widen(const MatrixXi& A) { return A.cast<i64>(); }

MatrixXi to_int(const MatrixXl& A) {
  MatrixXi out(A.rows(), A.cols());
  for (Eigen::Index i = 0; i < A.size(); ++i) {
    if (A(i) > INT32_MAX || A(i) < INT32_MIN) throw NumericalError("matching: result entry exceeds int range");
    out(i) = static_cast<int>(A(i));
  }
  return out;
}

/// Exact inverse of an antisymmetric unimodular Ω; InputError naming `name` otherwise.
MatrixXl check_omega(const MatrixXi& omega, Eigen::Index n, const char* name) {
  if (omega.rows() != n || omega.cols() != n)
    throw InputError(std::string("matching: ") + name + " must be " + shape(n, n) + ", got " +
                     shape(omega.rows(), omega.cols()));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      if (omega(i, j) != -omega(j, i))
        throw InputError(std::string("matching: ") + name + " is not antisymmetric at entry (" + std::to_string(i) +
                         ", " + std::to_string(j) + ")");
  std::optional<MatrixXl> inverse;
  try {
    inverse = unimodular_inverse(widen(omega));
  } catch (const NumericalError&) {
    throw InputError(std::string("matching: ") + name + " has entries too large for exact elimination");
  }
  if (!inverse) throw InputError(std::string("matching: ") + name + " is not unimodular (det != ±1)");
  return *inverse;
}

}  // namespace

std::string to_string(MatchingStatus status) {
  switch (status) {
    case MatchingStatus::Optimal: return "optimal";
    case MatchingStatus::Cutoff: return "cutoff";
    case MatchingStatus::TimeLimit: break;
  }
  return "time_limit";
}

bool is_symplectic(const MatrixXi& M, const MatrixXi& omega_a, const MatrixXi& omega_b) {
  const Eigen::Index n = M.rows();
  if (M.cols() != n || omega_a.rows() != n || omega_a.cols() != n || omega_b.rows() != n || omega_b.cols() != n)
    return false;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      i128 v = 0;
      for (Eigen::Index a = 0; a < n; ++a)
        for (Eigen::Index b = 0; b < n; ++b)
          v += static_cast<i128>(M(i, a)) * omega_a(a, b) * M(j, b);
      if (v != omega_b(i, j)) return false;
    }
  return true;
}

double matching_objective(const MatchingProblem& problem, const MatrixXi& M) {
  const Eigen::Index n = problem.gram.rows();
  if (M.rows() != n || M.cols() != n || problem.target.rows() != n || problem.target.cols() != n)
    throw InputError("matching_objective: expected " + shape(n, n) + " matrices");
  double total = 0;  // same evaluation order as the solver
  for (Eigen::Index j = 0; j < n; ++j) {
    double col = 0;
    for (Eigen::Index a = 0; a < n; ++a) {
      double row = 0;
      for (Eigen::Index b = 0; b < n; ++b) row += problem.gram(a, b) * (M(b, j) - problem.target(b, j));
      col += (M(a, j) - problem.target(a, j)) * row;
    }
    total += col;
  }
  return total;
}

std::vector<int> uninformative_columns(const Eigen::MatrixXd& gram, const Eigen::MatrixXd& target) {
  const Eigen::Index n = gram.rows();
  std::vector<int> out;
  if (n == 0) return out;
  // Nearest lattice points are searched in an LLL basis of Zⁿ (G-metric), which keeps ill-conditioned G cheap.
  MatrixXl B = MatrixXl::Identity(n, n);
  lll_reduce(B, gram);
  const Eigen::MatrixXd Bd = B.cast<double>();
  const Eigen::MatrixXd R = Eigen::LLT<Eigen::MatrixXd>(Bd.transpose() * gram * Bd).matrixU();
  const Eigen::MatrixXd Binv = Bd.inverse();
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd c = target.col(j);
    const double origin = c.dot(gram * c);
    std::vector<i64> y;
    const double nearest = closest_point(
        R, Binv * c, origin, 1 << 20,
        [](const std::vector<i64>& v) { return std::any_of(v.begin(), v.end(), [](i64 x) { return x != 0; }); }, y);
    if (std::isinf(nearest)) out.push_back(static_cast<int>(j));  // no nonzero point is closer than 0
  }
  return out;
}

MatchingResult solve_symplectic_matching(const MatchingProblem& problem, const MatchingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = problem.gram.rows();
  if (problem.gram.cols() != n) throw InputError("matching: gram must be square, got " + shape(n, problem.gram.cols()));
  if (n % 2 != 0) throw InputError("matching: gram is " + shape(n, n) + ", size must be even (2g)");
  if (n > 64) throw InputError("matching: size " + std::to_string(n) + " exceeds the supported 64 (genus 32)");
  if (problem.target.rows() != n || problem.target.cols() != n)
    throw InputError("matching: target must be " + shape(n, n) + ", got " +
                     shape(problem.target.rows(), problem.target.cols()));
  const double scale = n > 0 ? problem.gram.cwiseAbs().maxCoeff() : 1.0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!std::isfinite(problem.gram(i, j)))
        throw InputError("matching: gram entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
      if (!std::isfinite(problem.target(i, j)))
        throw InputError("matching: target entry (" + std::to_string(i) + ", " + std::to_string(j) +
                         ") is not finite");
      if (std::abs(problem.target(i, j)) > limits::kMaxTargetEntry)
        throw InputError("matching: target entry (" + std::to_string(i) + ", " + std::to_string(j) + ") = " +
                         number(problem.target(i, j)) + " is beyond the supported ±" +
                         number(limits::kMaxTargetEntry));
      if (std::abs(problem.gram(i, j) - problem.gram(j, i)) > 1e-9 * scale)
        throw InputError("matching: gram is not symmetric at entry (" + std::to_string(i) + ", " +
                         std::to_string(j) + ")");
    }
  const MatrixXl K = check_omega(problem.omega_b, n, "omega_b");
  const MatrixXl T = check_omega(problem.omega_a, n, "omega_a");
  if (!(options.time_limit >= 0)) throw InputError("matching: time limit must be >= 0");
  if (!(options.runner_up_gap >= 0) || !std::isfinite(options.runner_up_gap))
    throw InputError("matching: runner_up_gap must be finite and >= 0");
  if (!(options.runner_up_time_limit >= 0)) throw InputError("matching: runner_up_time_limit must be >= 0");
  if (std::isnan(options.cutoff)) throw InputError("matching: cutoff must not be NaN");
  if (options.threads < 0 || options.threads > MatchingOptions::kMaxThreads)
    throw InputError("matching: threads must be between 0 (one per core) and " +
                     std::to_string(MatchingOptions::kMaxThreads) + ", got " + std::to_string(options.threads));

  MatchingResult result;
  if (n == 0) return result;  // genus 0: the empty map is the only one
  const Eigen::MatrixXd G = 0.5 * (problem.gram + problem.gram.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G, Eigen::EigenvaluesOnly);
  const double lowest = eig.eigenvalues()(0), highest = eig.eigenvalues()(n - 1);
  if (eig.info() != Eigen::Success || !(lowest > 0))
    throw InputError("matching: gram is not positive definite (smallest eigenvalue " + number(lowest) + ")");
  if (!(lowest * limits::kMaxGramCondition > highest))
    throw InputError("matching: gram is too ill-conditioned: eigenvalues from " + number(lowest) + " to " +
                     number(highest) + ", condition number " + number(highest / lowest) + " (at most " +
                     number(limits::kMaxGramCondition) + " is supported)");

  SolverOutput out = solve_exact(G, problem.target, K, T, options);

  // Verify before returning: integer, M Ω_A Mᵀ = Ω_B, and an exact integer inverse (det ±1).
  result.cohomology_map = to_int(out.best);
  if (!is_symplectic(result.cohomology_map, problem.omega_a, problem.omega_b))
    throw NumericalError("matching: internal error, result is not symplectic");
  // M̄^{-T} = Ω_B⁻¹ M̄ Ω_A; check (M̄^{-T})ᵀ M̄ = I exactly.
  const auto homology_map_of = [&](const MatrixXl& cohomology, const char* what) {
    const MatrixXl H = multiply(multiply(K, cohomology), widen(problem.omega_a));
    if (multiply(H.transpose(), cohomology) != MatrixXl::Identity(n, n))
      throw NumericalError(std::string("matching: internal error, ") + what + " is not unimodular");
    return to_int(H);
  };
  result.homology_map = homology_map_of(out.best, "result");
  result.objective = matching_objective(problem, result.cohomology_map);
  result.lower_bound = std::min(out.lower_bound, result.objective);
  result.status = out.optimal ? MatchingStatus::Optimal : out.cut_off ? MatchingStatus::Cutoff : MatchingStatus::TimeLimit;
  result.nodes = out.nodes;
  if (out.second) {
    MatrixXi second = to_int(*out.second);
    if (!is_symplectic(second, problem.omega_a, problem.omega_b) || second == result.cohomology_map)
      throw NumericalError("matching: internal error, invalid runner-up");
    result.runner_up_objective = matching_objective(problem, second);
    result.runner_up_homology_map = homology_map_of(*out.second, "runner-up");
    result.runner_up_differing_columns = differing_columns(second, result.cohomology_map);
    result.runner_up = std::move(second);
  } else {
    result.runner_up_objective = out.second_objective;
  }
  result.runner_up_proven = out.runner_up_proven;
  result.first_incumbent_objective = out.first_incumbent_objective;
  result.unit = out.unit;
  result.proof_seconds = out.proof_seconds;
  result.uninformative_columns = uninformative_columns(G, problem.target);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace homap
