#pragma once
// The matching problem as the exact search sees it (K = Ω_B⁻¹, T = Ω_A⁻¹, validated), with the exact column
// arithmetic every part of the search shares.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "matching/lattice.h"

namespace homap::matching_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline i64 gcd_abs(i64 a, i64 b) {
  a = a < 0 ? -a : a;
  b = b < 0 ? -b : b;
  while (b) {
    const i64 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

/// Immutable after construction; copied into every worker (small next to a node's lists).
struct Problem {
  Problem(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T);

  int n;
  Eigen::MatrixXd G, C;
  MatrixXl K, T, Tinv;
  double s = 1;                                 // det(G)^{1/n}, the cost unit
  std::vector<VectorXl> right_dirs, left_dirs;  // transvection directions (transvections.h)

  /// (z − c_j)ᵀ G (z − c_j). The one formula for a column's cost: lists, bounds and frontiers compare these
  /// values, so every caller must get bitwise the same number for the same point.
  double column_cost(int j, const i64* z) const {
    constexpr int kStack = 64;  // n = 2g <= 64 without allocating
    double stack[kStack];
    std::vector<double> heap(n > kStack ? n : 0);
    double* e = n > kStack ? heap.data() : stack;
    const double* c = C.col(j).data();
    for (int a = 0; a < n; ++a) e[a] = static_cast<double>(z[a]) - c[a];
    double total = 0;
    for (int a = 0; a < n; ++a) {
      const double* g = G.col(a).data();  // G symmetric: column a is row a
      double row = 0;
      for (int b = 0; b < a; ++b) row += g[b] * e[b];
      total += e[a] * (2 * row + g[a] * e[a]);
    }
    return total;
  }

  double objective(const MatrixXl& M) const {
    double total = 0;
    for (int j = 0; j < n; ++j) total += column_cost(j, M.col(j).data());
    return total;
  }

  bool satisfies(const MatrixXl& M) const { return multiply(M.transpose(), multiply(K, M)) == T; }

  /// Σ_l a[l] b[l] in 64-bit arithmetic, or nullopt on overflow or beyond ±2^62 (the hot loops of list
  /// filtering; callers fall back to 128 bits).
  std::optional<i64> dot64(const i64* a, const i64* b) const {
    long long acc = 0;
    for (int l = 0; l < n; ++l) {
      long long p;
      if (__builtin_mul_overflow(a[l], b[l], &p) || __builtin_add_overflow(acc, p, &acc)) return std::nullopt;
    }
    if (acc >= (i64{1} << 62) || acc <= -(i64{1} << 62)) return std::nullopt;
    return acc;
  }

  /// Σ_l a[l] b[l] exactly.
  i128 dot128(const i64* a, const i64* b) const {
    i128 v = 0;
    for (int l = 0; l < n; ++l) v += static_cast<i128>(a[l]) * b[l];
    return v;
  }

  /// Σ_l a[l] b[l] == t exactly (a value too large to store is simply not t).
  bool dot_equals(const i64* a, const i64* b, i64 t) const {
    if (const auto fast = dot64(a, b)) return *fast == t;
    return dot128(a, b) == t;
  }

  /// Kᵀ z, so that zᵀ K z' = (Kᵀ z) · z'.
  VectorXl pairing_vector(const i64* z) const {
    VectorXl kz(n);
    for (int l = 0; l < n; ++l) kz(l) = narrow(dot128(z, K.col(l).data()));
    return kz;
  }

  /// zᵀ K z' with kz = Kᵀ z.
  i64 pairing(const VectorXl& kz, const i64* z) const { return narrow(dot128(kz.data(), z)); }

  /// zᵀ K z' == t with kz = Kᵀ z.
  bool pairs_to(const VectorXl& kz, const i64* z, i64 t) const { return dot_equals(kz.data(), z, t); }

  /// gcd(zᵀ K B) == 1 for KB = K·B: fixing z keeps a unimodular completion possible.
  bool admissible(const MatrixXl& KB, const i64* z) const {
    i64 g = 0;
    for (Eigen::Index k = 0; k < KB.cols(); ++k) {
      const i64* column = KB.col(k).data();
      const auto fast = dot64(z, column);
      g = gcd_abs(g, fast ? *fast : narrow(dot128(z, column)));
      if (g == 1) return true;
    }
    return false;
  }
};

}  // namespace homap::matching_detail
