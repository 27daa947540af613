#include "matching/lattice.h"

#include <limits>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "homap/error.h"

namespace homap::matching_detail {

i64 narrow(i128 value) {
  if (value >= kEntryLimit || value <= -kEntryLimit)
    throw NumericalError("matching: integer entry exceeds 2^31 (lattice basis blew up)");
  return static_cast<i64>(value);
}

MatrixXl multiply(const MatrixXl& A, const MatrixXl& B) {
  MatrixXl P(A.rows(), B.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      i128 s = 0;
      for (Eigen::Index k = 0; k < A.cols(); ++k) s += static_cast<i128>(A(i, k)) * B(k, j);
      P(i, j) = narrow(s);
    }
  return P;
}

std::optional<MatrixXl> unimodular_inverse(const MatrixXl& input) {
  const Eigen::Index n = input.rows();
  if (input.cols() != n) return std::nullopt;
  MatrixXl A = input;
  MatrixXl U = MatrixXl::Identity(n, n);
  auto axpy_row = [&](Eigen::Index dst, Eigen::Index src, i64 q) {  // row dst -= q * row src
    for (Eigen::Index k = 0; k < n; ++k) {
      A(dst, k) = narrow(static_cast<i128>(A(dst, k)) - static_cast<i128>(q) * A(src, k));
      U(dst, k) = narrow(static_cast<i128>(U(dst, k)) - static_cast<i128>(q) * U(src, k));
    }
  };
  // Euclid on each column by unimodular row operations: A becomes upper triangular.
  for (Eigen::Index c = 0; c < n; ++c) {
    for (;;) {
      Eigen::Index pivot = -1;
      for (Eigen::Index r = c; r < n; ++r)
        if (A(r, c) != 0 && (pivot < 0 || std::llabs(A(r, c)) < std::llabs(A(pivot, c)))) pivot = r;
      if (pivot < 0) return std::nullopt;  // singular
      A.row(c).swap(A.row(pivot));
      U.row(c).swap(U.row(pivot));
      bool cleared = true;
      for (Eigen::Index r = c + 1; r < n; ++r) {
        if (A(r, c) == 0) continue;
        axpy_row(r, c, A(r, c) / A(c, c));
        if (A(r, c) != 0) cleared = false;
      }
      if (cleared) break;
    }
    if (std::llabs(A(c, c)) != 1) return std::nullopt;  // |det| = product of |pivots| > 1
  }
  for (Eigen::Index c = n - 1; c >= 0; --c) {
    if (A(c, c) == -1) {
      A.row(c) *= -1;
      U.row(c) *= -1;
    }
    for (Eigen::Index r = 0; r < c; ++r)
      if (A(r, c) != 0) axpy_row(r, c, A(r, c));
  }
  return U;  // U · input = I
}

void lll_reduce(MatrixXl& B, const Eigen::MatrixXd& G, double delta) {
  const int d = static_cast<int>(B.cols());
  const int n = static_cast<int>(B.rows());
  if (d <= 1) return;
  const Eigen::MatrixXd Bd = B.cast<double>();
  const Eigen::MatrixXd Q = Bd.transpose() * G * Bd;
  Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(d, d);
  Eigen::VectorXd norm2(d);  // squared Gram–Schmidt norms
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < i; ++j) {
      double v = Q(i, j);
      for (int l = 0; l < j; ++l) v -= mu(j, l) * mu(i, l) * norm2(l);
      mu(i, j) = v / norm2(j);
    }
    double v = Q(i, i);
    for (int l = 0; l < i; ++l) v -= mu(i, l) * mu(i, l) * norm2(l);
    norm2(i) = v;
  }
  auto size_reduce = [&](int k, int l) {
    if (std::abs(mu(k, l)) <= 0.5) return;
    const double qd = std::round(mu(k, l));
    if (std::abs(qd) >= static_cast<double>(kEntryLimit)) throw NumericalError("matching: LLL coefficient overflow");
    const i64 q = static_cast<i64>(qd);
    for (int r = 0; r < n; ++r) B(r, k) = narrow(static_cast<i128>(B(r, k)) - static_cast<i128>(q) * B(r, l));
    mu(k, l) -= qd;
    for (int i = 0; i < l; ++i) mu(k, i) -= qd * mu(l, i);
  };
  int k = 1;
  long long guard = 0;
  while (k < d && ++guard < 200000) {  // the guard only protects against floating-point cycling
    size_reduce(k, k - 1);
    if (norm2(k) < (delta - mu(k, k - 1) * mu(k, k - 1)) * norm2(k - 1)) {
      const double m = mu(k, k - 1);
      const double nb = norm2(k) + m * m * norm2(k - 1);
      B.col(k).swap(B.col(k - 1));
      for (int j = 0; j < k - 1; ++j) std::swap(mu(k, j), mu(k - 1, j));
      mu(k, k - 1) = m * norm2(k - 1) / nb;
      norm2(k) = norm2(k - 1) * norm2(k) / nb;
      norm2(k - 1) = nb;
      for (int i = k + 1; i < d; ++i) {
        const double t = mu(i, k);
        mu(i, k) = mu(i, k - 1) - m * t;
        mu(i, k - 1) = t + mu(k, k - 1) * mu(i, k);
      }
      k = std::max(k - 1, 1);
    } else {
      for (int l = k - 2; l >= 0; --l) size_reduce(k, l);
      ++k;
    }
  }
}

bool enumerate_ball(const Eigen::MatrixXd& R, const Eigen::VectorXd& ystar, double radius, long long max_visits,
                    const std::function<void(const std::vector<i64>&, double)>& emit, long long* visits_out,
                    const std::function<bool()>& stop) {
  const int d = static_cast<int>(R.rows());
  long long visits = 0;
  auto finish = [&](bool ok) {
    if (visits_out) *visits_out = visits;
    return ok;
  };
  if (radius < 0 || d == 0) return finish(true);
  std::vector<i64> y(d), hi(d);
  std::vector<double> center(d), partial(d + 1, 0.0);
  // Opens level i: the interval of y_i compatible with the partial sum of the levels above.
  auto open = [&](int i) {
    double c = ystar(i);
    for (int k = i + 1; k < d; ++k) c -= R(i, k) / R(i, i) * (static_cast<double>(y[k]) - ystar(k));
    center[i] = c;
    const double rest = radius - partial[i + 1];
    if (rest < 0) return false;
    const double w = std::sqrt(rest) / R(i, i);
    const double lo = std::ceil(c - w), up = std::floor(c + w);
    if (lo > up) return false;
    if (std::abs(lo) > 1e15 || std::abs(up) > 1e15) throw NumericalError("matching: enumeration radius too large");
    y[i] = static_cast<i64>(lo);
    hi[i] = static_cast<i64>(up);
    return true;
  };
  int i = d - 1;
  if (!open(i)) return finish(true);
  for (;;) {
    if (y[i] > hi[i]) {
      if (++i == d) break;
      ++y[i];
      continue;
    }
    if (++visits > max_visits) return finish(false);
    if (stop && visits % 1024 == 0 && stop()) return finish(false);
    const double t = R(i, i) * (static_cast<double>(y[i]) - center[i]);
    partial[i] = partial[i + 1] + t * t;
    if (i == 0) {
      emit(y, partial[0]);
      ++y[0];
      continue;
    }
    --i;
    if (!open(i)) {
      ++i;
      ++y[i];
    }
  }
  return finish(true);
}

double closest_point(const Eigen::MatrixXd& R, const Eigen::VectorXd& ystar, double radius, long long max_visits,
                     const std::function<bool(const std::vector<i64>&)>& accept, std::vector<i64>& best,
                     long long* visits_out, const std::function<bool()>& stop) {
  const int d = static_cast<int>(R.rows());
  long long visits = 0;
  double found = std::numeric_limits<double>::infinity();
  auto finish = [&](double value) {
    if (visits_out) *visits_out = visits;
    return value;
  };
  if (d == 0) {
    best.clear();
    return finish(accept(best) && radius > 0 ? 0.0 : found);
  }
  std::vector<i64> y(d), step(d);
  std::vector<double> center(d), partial(d + 1, 0.0);
  // Level i starts at the integer nearest its centre and then zig-zags outwards (nondecreasing distance).
  auto open = [&](int i) {
    double c = ystar(i);
    for (int k = i + 1; k < d; ++k) c -= R(i, k) / R(i, i) * (static_cast<double>(y[k]) - ystar(k));
    if (!(std::abs(c) < 1e15)) throw NumericalError("matching: closest-point centre out of range");
    center[i] = c;
    y[i] = static_cast<i64>(std::llround(c));
    step[i] = c >= static_cast<double>(y[i]) ? 1 : -1;
  };
  auto next = [&](int i) {
    y[i] += step[i];
    step[i] = step[i] > 0 ? -step[i] - 1 : -step[i] + 1;
  };
  int i = d - 1;
  open(i);
  for (;;) {
    if (++visits > max_visits) return finish(std::numeric_limits<double>::quiet_NaN());
    if (stop && visits % 1024 == 0 && stop()) return finish(std::numeric_limits<double>::quiet_NaN());
    const double t = R(i, i) * (static_cast<double>(y[i]) - center[i]);
    const double p = partial[i + 1] + t * t;
    if (p < radius) {
      if (i == 0) {
        if (accept(y)) {
          radius = found = p;
          best = y;
        }
        next(0);
      } else {
        partial[i] = p;
        open(--i);
      }
      continue;
    }
    if (++i == d) break;  // every further sibling here is farther: back up
    next(i);
  }
  return finish(found);
}

MatrixXl symplectic_basis(const MatrixXl& omega) {
  const int n = static_cast<int>(omega.rows());
  if (omega.cols() != n || n % 2 != 0) throw NumericalError("matching: symplectic basis of a non-square form");
  // Invariant A = U Ω Uᵀ; every operation acts on a basis vector (a row of U) and congruently on A.
  MatrixXl A = omega, U = MatrixXl::Identity(n, n);
  auto add = [&](int j, int i, i64 q) {  // b_j += q b_i
    if (q == 0) return;
    for (int c = 0; c < n; ++c) A(j, c) = narrow(static_cast<i128>(A(j, c)) + static_cast<i128>(q) * A(i, c));
    for (int r = 0; r < n; ++r) A(r, j) = narrow(static_cast<i128>(A(r, j)) + static_cast<i128>(q) * A(r, i));
    for (int c = 0; c < n; ++c) U(j, c) = narrow(static_cast<i128>(U(j, c)) + static_cast<i128>(q) * U(i, c));
  };
  auto swap = [&](int i, int j) {
    if (i == j) return;
    A.row(i).swap(A.row(j));
    A.col(i).swap(A.col(j));
    U.row(i).swap(U.row(j));
  };
  for (int k = 0; k < n; k += 2) {
    // Euclid on row k (columns > k) by congruence: leaves gcd = ±1 at (k, k+1) and zeros beyond.
    for (;;) {
      int p = -1;
      for (int j = k + 1; j < n; ++j)
        if (A(k, j) != 0 && (p < 0 || std::llabs(A(k, j)) < std::llabs(A(k, p)))) p = j;
      if (p < 0) throw NumericalError("matching: form is degenerate (not unimodular)");
      swap(k + 1, p);
      bool single = true;
      for (int j = k + 2; j < n; ++j) {
        add(j, k + 1, -(A(k, j) / A(k, k + 1)));
        if (A(k, j) != 0) single = false;
      }
      if (single) break;
    }
    if (std::llabs(A(k, k + 1)) != 1) throw NumericalError("matching: form is not unimodular");
    if (A(k, k + 1) < 0) {  // negate b_{k+1}
      A.row(k + 1) *= -1;
      A.col(k + 1) *= -1;
      U.row(k + 1) *= -1;
    }
    // Split the hyperbolic pair off: b_j ⟂ b_k already, make b_j ⟂ b_{k+1} by adding a multiple of b_k.
    for (int j = k + 2; j < n; ++j) add(j, k, -A(j, k + 1));
  }
  // Pairs (b_0, b_1), (b_2, b_3), ... reordered to e_1..e_g, f_1..f_g.
  const int g = n / 2;
  MatrixXl out(n, n);
  for (int i = 0; i < g; ++i) {
    out.row(i) = U.row(2 * i);
    out.row(g + i) = U.row(2 * i + 1);
  }
  return out;
}

}  // namespace homap::matching_detail
