// Synthetic planted instances (homap/testing.h: tests, benchmarks, Python users who want to try the solver).
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>

#include "homap/error.h"
#include "homap/matching.h"
#include "homap/testing.h"
#include "matching/lattice.h"

namespace homap {
namespace {
using namespace matching_detail;

/// Product of `steps` random elementary matrices I ± e_i e_jᵀ (i ≠ j): unimodular with small entries.
MatrixXl random_unimodular(int n, int steps, std::mt19937_64& rng) {
  MatrixXl U = MatrixXl::Identity(n, n);
  std::uniform_int_distribution<int> index(0, n - 1), coin(0, 1);
  for (int s = 0; s < steps && n > 1; ++s) {
    const int i = index(rng);
    int j = index(rng);
    if (j == i) j = (i + 1) % n;
    const i64 e = coin(rng) ? 1 : -1;
    U.row(i) += e * U.row(j);
  }
  return U;
}

/// Product of random symplectic transvections X = I + k v vᵀ J, v ∈ {e_i, e_i ± e_j}, k = ±1.
MatrixXl random_symplectic(int n, int steps, std::mt19937_64& rng) {
  const MatrixXl J = canonical_symplectic_form(n / 2).cast<i64>();
  MatrixXl S = MatrixXl::Identity(n, n);
  std::uniform_int_distribution<int> index(0, n - 1), coin(0, 1), kind(0, 2);
  for (int s = 0; s < steps; ++s) {
    VectorXl v = VectorXl::Zero(n);
    const int i = index(rng);
    v(i) = 1;
    const int type = kind(rng);
    if (type > 0) {
      int j = index(rng);
      if (j == i) j = (i + 1) % n;
      v(j) = type == 1 ? 1 : -1;
    }
    const i64 k = coin(rng) ? 1 : -1;
    const MatrixXl vvJ = multiply(MatrixXl(v), multiply(MatrixXl(v.transpose()), J));
    S = multiply(S, MatrixXl(MatrixXl::Identity(n, n) + k * vvJ));
  }
  return S;
}

}  // namespace

MatrixXi canonical_symplectic_form(int genus) {
  if (genus < 0) throw InputError("canonical_symplectic_form: genus must be >= 0");
  MatrixXi J = MatrixXi::Zero(2 * genus, 2 * genus);
  for (int i = 0; i < genus; ++i) {
    J(i, genus + i) = 1;
    J(genus + i, i) = -1;
  }
  return J;
}

PlantedMatching planted_matching_instance(int genus, double sigma, double condition, bool canonical,
                                          unsigned long long seed) {
  if (genus < 1 || genus > 32) throw InputError("planted_matching_instance: genus must be in 1..32");
  if (!(condition >= 1) || !(sigma >= 0)) throw InputError("planted_matching_instance: need condition >= 1, sigma >= 0");
  const int n = 2 * genus;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  Eigen::MatrixXd X(n, n);
  for (int i = 0; i < X.size(); ++i) X(i) = normal(rng);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(X).householderQ();
  Eigen::VectorXd t(n);
  for (int i = 0; i < n; ++i) t(i) = i == 0 ? 0.0 : i == 1 ? 1.0 : uniform(rng);
  t.array() -= t.mean();  // det 1
  const Eigen::VectorXd lambda = (t.array() * std::log(condition)).exp();
  Eigen::MatrixXd G = Q * lambda.asDiagonal() * Q.transpose();
  G = 0.5 * (G + G.transpose()).eval();

  const MatrixXl J = canonical_symplectic_form(genus).cast<i64>();
  MatrixXl S = random_symplectic(n, 2 * n, rng);
  MatrixXl omega_a = J, omega_b = J, M = S;
  if (!canonical) {  // Ω = Uᵀ J U on both sides, M = U_Bᵀ S U_A^{-T}
    const MatrixXl UA = random_unimodular(n, n, rng), UB = random_unimodular(n, n, rng);
    omega_a = multiply(multiply(UA.transpose(), J), UA);
    omega_b = multiply(multiply(UB.transpose(), J), UB);
    const MatrixXl UAinv = *unimodular_inverse(UA);
    M = multiply(multiply(UB.transpose(), S), UAinv.transpose());
  }

  Eigen::LLT<Eigen::MatrixXd> llt(G);
  Eigen::MatrixXd E(n, n);
  for (int i = 0; i < E.size(); ++i) E(i) = sigma * normal(rng);
  llt.matrixU().solveInPlace(E);  // e_j = σ L^{-T} ξ_j

  PlantedMatching out;
  out.problem.gram = G;
  out.problem.target = M.cast<double>() + E;
  out.problem.omega_a = omega_a.cast<int>();
  out.problem.omega_b = omega_b.cast<int>();
  out.planted = M.cast<int>();
  return out;
}

PlantedMatching benchmark_matching_instance(int genus, double sigma, int index) {
  if (index < 0) throw InputError("benchmark_matching_instance: index must be >= 0");
  const unsigned long long seed = 7919ull * genus + 104729ull * static_cast<unsigned long long>(index) +
                                  static_cast<unsigned long long>(1000 * (sigma + 2));
  std::mt19937_64 rng(seed);
  const double condition = std::pow(10.0, 1.0 + std::uniform_real_distribution<double>(0, 1)(rng));
  PlantedMatching inst = planted_matching_instance(genus, sigma < 0 ? 0.1 : sigma, condition, index % 2 == 0, seed);
  if (sigma < 0) {
    const int n = 2 * genus, zeros = std::max(1, n / 4);
    for (int z = 0; z < zeros; ++z) inst.problem.target.col((z * 7 + index) % n).setZero();
  }
  return inst;
}

}  // namespace homap
