// Symplectic transvections (transvections.h): the local search moves and the symplectic-basis fallback.
#include "matching/transvections.h"

#include <cmath>
#include <utility>

#include "homap/error.h"
#include "homap/matching.h"
#include "matching/tuning.h"

namespace homap::matching_detail {
namespace {

struct Transvection {
  int side, i, j, sign;  // side 0: M(I + k v vᵀ T), 1: (I + k v vᵀ K)M; v = d_i (+ sign·d_j if j ≠ i)
};

/// Calls visit(A, Bc, t) for every symplectic transvection M ← M(I + k v vᵀ T) (columns change by
/// k r_j a with a = M v, r = Tᵀ v) and M ← (I + k u uᵀ K) M (a = u, r_j = uᵀ K m_j), with v, u ∈ {d_i,
/// d_i ± d_j} over the unit vectors and a symplectic basis of the side's form (for forms far from J the
/// unit vectors alone miss the moves that matter): the objective changes by A k² + 2 Bc k. visit returns
/// false to stop. a and r are linear in v, so A and Bc of every pair come from m x m Gram matrices of the
/// directions' a_i, r_i (O(1) per move; transvection_vectors() gives the exact a, r of a chosen one).
template <class Visit>
void for_each_transvection(const Problem& prob, const MatrixXl& M, Visit&& visit) {
  const Eigen::MatrixXd D = prob.G * (M.cast<double>() - prob.C);  // column j: G (m_j − c_j)
  const MatrixXl KMt = multiply(prob.K, M).transpose();
  for (int side = 0; side < 2; ++side) {
    const std::vector<VectorXl>& dirs = side == 0 ? prob.right_dirs : prob.left_dirs;
    const int m = static_cast<int>(dirs.size());
    MatrixXl V(prob.n, m);
    for (int i = 0; i < m; ++i) V.col(i) = dirs[i];
    const Eigen::MatrixXd A = (side == 0 ? multiply(M, V) : V).cast<double>();
    const Eigen::MatrixXd R = (side == 0 ? multiply(prob.T.transpose(), V) : multiply(KMt, V)).cast<double>();
    const Eigen::MatrixXd PA = A.transpose() * prob.G * A, PR = R.transpose() * R, Q = A.transpose() * D * R;
    for (int i = 0; i < m; ++i)
      for (int j = i; j < m; ++j)
        for (int sign = (i == j ? 1 : -1); sign <= 1; sign += 2) {
          double aGa = PA(i, i), rr = PR(i, i), Bc = Q(i, i);
          if (j != i) {
            if (dirs[i] == -sign * dirs[j]) continue;  // v = 0
            aGa += 2 * sign * PA(i, j) + PA(j, j);
            rr += 2 * sign * PR(i, j) + PR(j, j);
            Bc += sign * (Q(i, j) + Q(j, i)) + Q(j, j);
          }
          if (!visit(aGa * rr, Bc, Transvection{side, i, j, sign})) return;
        }
  }
}

/// The exact a, r of a transvection of M (see for_each_transvection).
std::pair<VectorXl, VectorXl> transvection_vectors(const Problem& prob, const MatrixXl& M, const Transvection& t) {
  const std::vector<VectorXl>& dirs = t.side == 0 ? prob.right_dirs : prob.left_dirs;
  VectorXl v = dirs[t.i];
  if (t.j != t.i) v += t.sign * dirs[t.j];
  if (t.side == 0) return {multiply(M, MatrixXl(v)), multiply(MatrixXl(prob.T.transpose()), MatrixXl(v))};
  return {v, multiply(MatrixXl(multiply(prob.K, M).transpose()), MatrixXl(v))};
}

void apply_transvection(const Problem& prob, MatrixXl& M, const VectorXl& a, const VectorXl& r, i64 k) {
  for (int c = 0; c < prob.n; ++c)
    for (int row = 0; row < prob.n; ++row)
      M(row, c) = narrow(static_cast<i128>(M(row, c)) + static_cast<i128>(k) * r(c) * a(row));
}

}  // namespace

std::vector<VectorXl> transvection_directions(const MatrixXl& form) {
  const int n = static_cast<int>(form.rows());
  std::vector<VectorXl> dirs;
  for (int i = 0; i < n; ++i) dirs.push_back(VectorXl::Unit(n, i));
  try {
    const MatrixXl V = symplectic_basis(form);
    for (int i = 0; i < n; ++i) {
      const VectorXl w = V.row(i).transpose();
      if ((w.array() != 0).count() > 1) dirs.push_back(w);
    }
  } catch (const NumericalError&) {  // entries out of range: unit vectors only
  }
  return dirs;
}

// M = V_Kᵀ V_T^{-T} with V_K K V_Kᵀ = J = V_T T V_Tᵀ, so Mᵀ K M = V_T⁻¹ J V_T^{-T} = T exactly; with
// V_T⁻¹ = −T V_Tᵀ J (no elimination, whose intermediates can overflow) M = −V_Kᵀ J V_T T.
std::optional<MatrixXl> symplectic_fallback(const Problem& prob) {
  try {
    const MatrixXl VK = symplectic_basis(prob.K), VT = symplectic_basis(prob.T);
    const MatrixXl J = canonical_symplectic_form(prob.n / 2).cast<i64>();
    MatrixXl M = multiply(multiply(multiply(VK.transpose(), J), VT), prob.T);
    M = -M;
    if (prob.satisfies(M)) return M;
  } catch (const NumericalError&) {
  }
  return std::nullopt;
}

bool local_search(const Problem& prob, const Budget& budget, MatrixXl& M, int max_rounds, double deadline) {
  bool any = false;
  if (std::isinf(deadline)) deadline = budget.time_limit() + kGrace;
  for (int round = 0; round < max_rounds && budget.elapsed() <= deadline; ++round) {
    std::optional<Transvection> move;
    i64 k_best = 0;
    for_each_transvection(prob, M, [&](double A, double Bc, const Transvection& t) {
      const double kd = std::round(-Bc / A);
      if (kd == 0 || std::abs(kd) > 1e6 || A * kd * kd + 2 * Bc * kd >= -1e-9 * (prob.s + std::abs(Bc))) return true;
      move = t, k_best = static_cast<i64>(kd);
      return false;
    });
    if (!move) break;
    const auto [a, r] = transvection_vectors(prob, M, *move);
    apply_transvection(prob, M, a, r, k_best);
    any = true;
  }
  return any;
}

std::optional<MatrixXl> best_neighbor(const Problem& prob, const MatrixXl& M) {
  double best = kInf;
  std::optional<Transvection> move;
  i64 k_best = 0;
  for_each_transvection(prob, M, [&](double A, double Bc, const Transvection& t) {
    double kd = std::round(-Bc / A);
    if (kd == 0) kd = Bc > 0 ? -1 : 1;
    if (std::abs(kd) > 1e6) return true;
    const double delta = A * kd * kd + 2 * Bc * kd;
    if (delta < best) best = delta, move = t, k_best = static_cast<i64>(kd);
    return true;
  });
  if (!move) return std::nullopt;
  const auto [a, r] = transvection_vectors(prob, M, *move);
  MatrixXl N = M;
  apply_transvection(prob, N, a, r, k_best);
  return N;
}

}  // namespace homap::matching_detail
