#include "maps/weighted_fit.h"

#include <algorithm>
#include <complex>

#include "maps/transport.h"

namespace homap::maps_detail {
namespace {

// Complex columns as [real parts, imaginary parts] and back: the systems are real.
Eigen::MatrixXd fit_real_columns(const Eigen::MatrixXcd& z) {
  Eigen::MatrixXd parts(z.rows(), 2 * z.cols());
  parts << z.real(), z.imag();
  return parts;
}

Eigen::MatrixXcd fit_complex_columns(const Eigen::MatrixXd& x) {
  const Index k = Index(x.cols()) / 2;
  Eigen::MatrixXcd z(x.rows(), k);
  z.real() = x.leftCols(k);
  z.imag() = x.rightCols(k);
  return z;
}

// Position of entry (row, col) in a compressed matrix's value array, or -1.
Index fit_entry_position(const SparseMatrix& m, Index row, Index col) {
  const auto* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const auto* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  const auto* it = std::lower_bound(begin, end, row);
  return it != end && *it == row ? Index(it - m.innerIndexPtr()) : -1;
}

// FNV-1a of a matrix's size and bytes: identifies the data a stored solution fits.
std::uint64_t fit_hash(const Eigen::MatrixXcd& d) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const unsigned char* p, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  const Index shape[2] = {Index(d.rows()), Index(d.cols())};
  mix(reinterpret_cast<const unsigned char*>(shape), sizeof shape);
  mix(reinterpret_cast<const unsigned char*>(d.data()), size_t(d.size()) * sizeof(std::complex<double>));
  return h;
}

}  // namespace

WeightedFit::WeightedFit(SparseMatrix P_b, SparseMatrix unit_smoothness, bool many_systems, Index iterative_from)
    : P_b_(std::move(P_b)),
      P_bt_(P_b_.transpose()),
      S_(std::move(unit_smoothness)),
      many_systems_(many_systems),
      iterative_from_(iterative_from) {
  S_.makeCompressed();
  P_bt_.makeCompressed();
  P_b_.makeCompressed();
  if (Index(S_.rows()) >= iterative_from) {  // and every vertex of B in some sample's face
    iterative_ = true;
    for (Index v = 0; v < Index(P_b_.cols()) && iterative_; ++v)
      iterative_ = P_b_.outerIndexPtr()[v + 1] > P_b_.outerIndexPtr()[v];
  }
  for (Index i = 0; i < Index(P_bt_.cols()); ++i)
    for (auto p = P_bt_.outerIndexPtr()[i]; p < P_bt_.outerIndexPtr()[i + 1]; ++p)
      for (auto q = P_bt_.outerIndexPtr()[i]; q < P_bt_.outerIndexPtr()[i + 1]; ++q) {
        const Index at = fit_entry_position(S_, P_bt_.innerIndexPtr()[p], P_bt_.innerIndexPtr()[q]);
        if (at < 0) {
          scatter_.clear();
          return;
        }
        scatter_.push_back(at);
      }
}

SparseMatrix WeightedFit::assemble(const Eigen::VectorXd& c, double w) const {
  SparseMatrix K;
  if (!scatter_.empty() || P_bt_.nonZeros() == 0) {
    K = w * S_;
    double* values = K.valuePtr();
    const double* b = P_bt_.valuePtr();
    size_t next = 0;
    for (Index i = 0; i < Index(P_bt_.cols()); ++i)
      for (auto p = P_bt_.outerIndexPtr()[i]; p < P_bt_.outerIndexPtr()[i + 1]; ++p)
        for (auto q = P_bt_.outerIndexPtr()[i]; q < P_bt_.outerIndexPtr()[i + 1]; ++q)
          values[scatter_[next++]] += c[i] * b[p] * b[q];
  } else {
    K = w * S_ + SparseMatrix(P_bt_ * c.asDiagonal() * P_b_);
  }
  return K;
}

void WeightedFit::factor(const Eigen::VectorXd& c, double w) const {
  if (solver_ && w == factored_w_ && c.size() == factored_c_.size() && c == factored_c_) return;
  const SparseMatrix K = assemble(c, w);
  if (solver_)
    solver_->refactorize(K);
  else
    solver_ = std::make_unique<PositiveDefiniteSolver>(
        K, many_systems_ ? PositiveDefiniteSolver::Reuse::Many : PositiveDefiniteSolver::Reuse::Once);
  factored_c_ = c;
  factored_w_ = w;
  ++counters_.factorizations;
}

Eigen::MatrixXd WeightedFit::apply(const Eigen::VectorXd& c, double w, const Eigen::MatrixXd& x) const {
  return w * (S_ * x) + P_bt_ * (c.asDiagonal() * (P_b_ * x));
}

Eigen::MatrixXcd WeightedFit::fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const {
  if (iterative(Index(d.cols()))) return dense_fit(c, w, d);
  factor(c, w);
  return solve_complex(*solver_, P_bt_ * (c.asDiagonal() * d));
}

Eigen::MatrixXcd WeightedFit::refit(const Eigen::VectorXd& c, const Eigen::VectorXd& base, double w,
                                    const Eigen::MatrixXcd& d) const {
  if (iterative(Index(d.cols())) || c.size() != base.size()) return fit(c, w, d);
  const Index changed = Index((c.array() != base.array()).count());
  if (!refits_iteratively(changed, Index(d.cols()))) return fit(c, w, d);
  // Block conjugate gradients: one recurrence per real column, one preconditioner solve for all of them per
  // iteration. K(c) = K(base) − P_bᵀ diag(base − c) P_b, so the preconditioned matrix is the identity plus a
  // change of rank ≤ `changed`: at most changed + 1 iterations in exact arithmetic, twice that for rounding.
  const Eigen::MatrixXd b = fit_real_columns(P_bt_ * (c.asDiagonal() * d));
  Eigen::MatrixXd x = fit_real_columns(fit(base, w, d));
  Eigen::MatrixXd r = b - apply(c, w, x);
  const Eigen::ArrayXd limit = kRefitTolerance * b.colwise().norm().transpose().array();
  const auto converged = [&] { return (r.colwise().norm().transpose().array() <= limit).all(); };
  Eigen::MatrixXd z = solver_->solve(r), p = z;
  Eigen::ArrayXd rz = r.cwiseProduct(z).colwise().sum().transpose().array();
  for (int iteration = 0; !converged(); ++iteration) {
    if (iteration > 2 * (changed + 1) + 2) {
      ++counters_.fallbacks;
      return fit(c, w, d);
    }
    ++counters_.iterations;
    const Eigen::MatrixXd q = apply(c, w, p);
    for (Index j = 0; j < Index(x.cols()); ++j) {
      const double pq = p.col(j).dot(q.col(j));
      if (!(pq > 0)) continue;  // this column's residual is already 0
      const double alpha = rz[j] / pq;
      x.col(j) += alpha * p.col(j);
      r.col(j) -= alpha * q.col(j);
    }
    z = solver_->solve(r);
    const Eigen::ArrayXd rz_next = r.cwiseProduct(z).colwise().sum().transpose().array();
    for (Index j = 0; j < Index(x.cols()); ++j)
      p.col(j) = z.col(j) + (rz[j] > 0 ? rz_next[j] / rz[j] : 0.0) * p.col(j);
    rz = rz_next;
  }
  return fit_complex_columns(x);
}

Eigen::MatrixXcd WeightedFit::dense_fit(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d) const {
  const std::uint64_t d_hash = fit_hash(d);
  Solution* same_c = nullptr;
  for (Solution& s : solutions_)
    if (s.c.size() == c.size() && s.c == c) same_c = &s;
  if (same_c && same_c->w == w && same_c->d_hash == d_hash && same_c->z.rows() == Index(P_b_.cols()) &&
      same_c->z.cols() == d.cols())
    return same_c->z;
  // Start from the same c's last solution, else the most recent one; its storage becomes this solution's.
  Solution s;
  if (same_c) {
    s = std::move(*same_c);
    solutions_.erase(solutions_.begin() + (same_c - solutions_.data()));
  } else if (!solutions_.empty()) {
    s.z = solutions_.back().z;
    if (solutions_.size() >= 4) solutions_.erase(solutions_.begin());  // 3 folds and the full map
  }
  if (s.z.rows() != Index(P_b_.cols()) || s.z.cols() != d.cols()) s.z = Eigen::MatrixXcd::Zero(P_b_.cols(), d.cols());
  if (!iterate(c, w, d, s.z)) {
    ++counters_.fallbacks;
    factor(c, w);
    s.z = solve_complex(*solver_, P_bt_ * (c.asDiagonal() * d));
  }
  s.c = c;
  s.w = w;
  s.d_hash = d_hash;
  solutions_.push_back(std::move(s));
  return solutions_.back().z;
}

bool WeightedFit::iterate(const Eigen::VectorXd& c, double w, const Eigen::MatrixXcd& d, Eigen::MatrixXcd& z) const {
  const SparseMatrix K = assemble(c, w);
  const Eigen::VectorXd inverse_diagonal = K.diagonal().cwiseInverse();
  if (!inverse_diagonal.allFinite() || !(inverse_diagonal.array() > 0).all()) return false;
  const Eigen::MatrixXcd rhs = P_bt_ * (c.asDiagonal() * d);
  const Index k = Index(d.cols());
  // Chunks of real columns (real and imaginary parts of the fields), 2, 4 or 8 wide (wider lost, docs/transport.md
  // "Cost"): one pass over K serves the chunk, and the work blocks stay small.
  for (Index first = 0; first < 2 * k;) {
    const Index left = 2 * k - first;
    const Index m = left <= 2 ? 2 : left <= 4 ? 4 : 8;
    const auto get = [&](const Eigen::MatrixXcd& from, Index j) -> Eigen::VectorXd {
      if (first + j >= 2 * k) return Eigen::VectorXd::Zero(from.rows());  // padding: converged at once
      return first + j < k ? Eigen::VectorXd(from.col(first + j).real())
                           : Eigen::VectorXd(from.col(first + j - k).imag());
    };
    Eigen::MatrixXd b(rhs.rows(), m), x(rhs.rows(), m);
    for (Index j = 0; j < m; ++j) {
      b.col(j) = get(rhs, j);
      x.col(j) = get(z, j);
    }
    const bool converged = m == 2   ? conjugate_gradients<2>(K, inverse_diagonal, b, x)
                           : m == 4 ? conjugate_gradients<4>(K, inverse_diagonal, b, x)
                                    : conjugate_gradients<8>(K, inverse_diagonal, b, x);
    if (!converged) return false;
    for (Index j = 0; j < m && first + j < 2 * k; ++j) {
      if (first + j < k)
        z.col(first + j).real() = x.col(j);
      else
        z.col(first + j - k).imag() = x.col(j);
    }
    first += m;
  }
  return true;
}

template <int W>
bool WeightedFit::conjugate_gradients(const SparseMatrix& K, const Eigen::VectorXd& inverse_diagonal,
                                      const Eigen::MatrixXd& b_columns, Eigen::MatrixXd& x_columns) const {
  using Block = Eigen::Matrix<double, Eigen::Dynamic, W, Eigen::RowMajor>;
  using Row = Eigen::Array<double, 1, W>;
  const Index n = Index(K.rows());
  const auto* outer = K.outerIndexPtr();
  const auto* inner = K.innerIndexPtr();
  const double* values = K.valuePtr();
  const Block b = b_columns;
  Block x = x_columns, r(n, W), p(n, W), q(n, W);
  // q = K y (K symmetric: its column i is its row i), returning Σ_i y_i ∘ q_i.
  const auto multiply = [&](const Block& y) {
    Row dot = Row::Zero();
    for (Index i = 0; i < n; ++i) {
      Row acc = Row::Zero();
      for (auto e = outer[i]; e < outer[i + 1]; ++e) acc += values[e] * y.row(inner[e]).array();
      q.row(i) = acc.matrix();
      dot += acc * y.row(i).array();
    }
    return dot;
  };
  multiply(x);
  Row rr = Row::Zero(), ry = Row::Zero(), limit = Row::Zero();
  for (Index i = 0; i < n; ++i) {
    const Row ri = b.row(i).array() - q.row(i).array();
    r.row(i) = ri.matrix();
    p.row(i) = (inverse_diagonal[i] * ri).matrix();
    rr += ri * ri;
    ry += inverse_diagonal[i] * ri * ri;
    limit += b.row(i).array().square();
  }
  limit *= kIterativeTolerance * kIterativeTolerance;
  for (int iteration = 0; !(rr <= limit).all(); ++iteration) {
    if (iteration == kIterationLimit) return false;
    ++counters_.dense_iterations;
    const Row pq = multiply(p);
    const Row alpha = (pq > 0).select(ry / pq, Row::Zero());
    Row ry_next = Row::Zero();
    rr.setZero();
    for (Index i = 0; i < n; ++i) {
      x.row(i).array() += alpha * p.row(i).array();
      const Row ri = r.row(i).array() - alpha * q.row(i).array();
      r.row(i) = ri.matrix();
      rr += ri * ri;
      ry_next += inverse_diagonal[i] * ri * ri;
    }
    const Row beta = (ry > 0).select(ry_next / ry, Row::Zero());
    for (Index i = 0; i < n; ++i)
      p.row(i) = (inverse_diagonal[i] * r.row(i).array() + beta * p.row(i).array()).matrix();
    ry = ry_next;
  }
  x_columns = x;
  return true;
}

}  // namespace homap::maps_detail
