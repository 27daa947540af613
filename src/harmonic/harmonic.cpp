#include "homap/harmonic.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "homap/error.h"
#include "homap/operators.h"

namespace homap {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr Index kFieldsPerSolve = 4;  // right-hand sides per CHOLMOD solve (BLAS-3 blocks, bounded scratch)

void check_forms(const Surface& s, const Eigen::MatrixXd& forms, const char* what) {
  if (forms.rows() != s.num_edges())
    throw InputError(std::string(what) + ": forms have " + std::to_string(forms.rows()) + " rows, the surface has " +
                     std::to_string(s.num_edges()) + " edges");
}

// d0ᵀ diag(w) y for every column of y (|E| x k) -> |V| x k, without an |E| x k temporary.
Eigen::MatrixXd weighted_codifferential(const Surface& s, const Eigen::VectorXd& w,
                                        const Eigen::Ref<const Eigen::MatrixXd>& y) {
  Eigen::MatrixXd div = Eigen::MatrixXd::Zero(s.num_vertices(), y.cols());
  for (Index j = 0; j < y.cols(); ++j)
    for (Index e = 0; e < s.num_edges(); ++e) {
      const double flux = w[e] * y(e, j);
      div(s.E()(e, 1), j) += flux;
      div(s.E()(e, 0), j) -= flux;
    }
  return div;
}

}  // namespace

HarmonicBasis harmonic_basis(const Surface& s, const HomologyBasis& basis) {
  const Index k = Index(basis.loops.size());
  if (basis.intersection_form.rows() != k || basis.intersection_form.cols() != k)
    throw InputError("harmonic_basis: intersection form is " + std::to_string(basis.intersection_form.rows()) + " x " +
                     std::to_string(basis.intersection_form.cols()) + " for " + std::to_string(k) + " loops");
  HarmonicBasis result;
  result.forms = Eigen::MatrixXd::Zero(s.num_edges(), k);
  if (k == 0) return result;

  // ∮_{a_i} dual(a_j) = Ω_ij, so ξ = [dual(a_1) .. dual(a_k)] Ω⁻¹ is an integer closed cochain basis with
  // ∮_{a_i} ξ_j = δ_ij. Each dual is supported near its loop: accumulate row by row.
  const MatrixXi omega_inverse = unimodular_inverse(basis.intersection_form);
  Eigen::MatrixXd& alpha = result.forms;
  for (Index i = 0; i < k; ++i) {
    const Eigen::VectorXi dual = poincare_dual(s, basis.loops[i]);
    const Eigen::RowVectorXd row = omega_inverse.row(i).cast<double>();
    for (Index e = 0; e < s.num_edges(); ++e)
      if (dual[e] != 0) alpha.row(e) += dual[e] * row;
  }

  // Harmonic representative α = ξ − d0 φ with L φ = d0ᵀ ⋆ ξ. L is singular (constants); the right-hand side
  // sums to zero, so pinning φ(0) = 0 (row and column 0 replaced by the identity) solves the full system exactly.
  // The factorization first, then the fields a few at a time: the right-hand sides and potentials are |V| x
  // kFieldsPerSolve scratch, not |V| x 2g held through the factorization (docs/harmonic.md, "Cost").
  const Eigen::VectorXd w = cotan_edge_weights(s);
  std::optional<PositiveDefiniteSolver> solver;
  {
    SparseMatrix L = cotan_laplacian(s);
    L.prune([](Index row, Index col, double) { return (row != 0 && col != 0) || (row == 0 && col == 0); });
    L.coeffRef(0, 0) = 1.0;
    solver.emplace(L);
  }
  for (Index j0 = 0; j0 < k; j0 += kFieldsPerSolve) {
    const Index b = std::min(kFieldsPerSolve, k - j0);
    Eigen::MatrixXd rhs = weighted_codifferential(s, w, alpha.middleCols(j0, b));
    rhs.row(0).setZero();
    const Eigen::MatrixXd phi = solver->solve(rhs);
    for (Index j = 0; j < b; ++j)
      for (Index e = 0; e < s.num_edges(); ++e) alpha(e, j0 + j) -= phi(s.E()(e, 1), j) - phi(s.E()(e, 0), j);
  }
  solver.reset();

  // Residuals, one column at a time (|V| scratch instead of |E| x 2g temporaries).
  for (Index f = 0; f < s.num_faces(); ++f)
    for (Index j = 0; j < k; ++j) {
      double sum = 0;
      for (int c = 0; c < 3; ++c) sum += s.sign(3 * f + c) * alpha(s.edge(3 * f + c), j);
      result.closedness_residual = std::max(result.closedness_residual, std::abs(sum));
    }
  Eigen::VectorXd divergence(s.num_vertices()), magnitude(s.num_vertices());
  for (Index j = 0; j < k; ++j) {
    divergence.setZero();
    magnitude.setZero();
    for (Index e = 0; e < s.num_edges(); ++e) {
      const double flux = w[e] * alpha(e, j);
      divergence[s.E()(e, 1)] += flux;
      divergence[s.E()(e, 0)] -= flux;
      magnitude[s.E()(e, 0)] += std::abs(flux);
      magnitude[s.E()(e, 1)] += std::abs(flux);
    }
    const double scale = magnitude.maxCoeff();
    if (scale > 0)
      result.coclosedness_residual = std::max(result.coclosedness_residual, divergence.cwiseAbs().maxCoeff() / scale);
  }
  const Eigen::MatrixXd periods = loop_integrals(s, basis.loops, alpha);
  result.duality_residual = (periods - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff();
  return result;
}

Eigen::MatrixXd loop_integrals(const Surface& s, const std::vector<Loop>& loops, const Eigen::MatrixXd& forms) {
  check_forms(s, forms, "loop_integrals");
  Eigen::MatrixXd integrals = Eigen::MatrixXd::Zero(Index(loops.size()), forms.cols());
  for (size_t i = 0; i < loops.size(); ++i)
    for (const Index h : loops[i]) {
      if (h < 0 || h >= s.num_halfedges())
        throw InputError("loop_integrals: loop " + std::to_string(i) + " has halfedge " + std::to_string(h) +
                         " out of range");
      integrals.row(Index(i)) += s.sign(h) * forms.row(s.edge(h));
    }
  return integrals;
}

Eigen::MatrixXd integrate_potentials(const Surface& s, const Eigen::MatrixXd& forms, Index root) {
  check_forms(s, forms, "integrate_potentials");
  if (root < 0 || root >= s.num_vertices())
    throw InputError("integrate_potentials: root vertex " + std::to_string(root) + " is out of range [0, " +
                     std::to_string(s.num_vertices()) + ")");
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(s.num_vertices(), forms.cols());
  std::vector<char> seen(s.num_vertices(), 0);
  std::vector<Index> queue;  // BFS order; the vector is the queue
  queue.reserve(s.num_vertices());
  queue.push_back(root);
  seen[root] = 1;
  for (size_t next = 0; next < queue.size(); ++next) {
    const Index u = queue[next], h0 = s.vertex_halfedge(u);
    Index h = h0;
    do {
      const Index v = s.head(h);
      if (!seen[v]) {
        seen[v] = 1;
        phi.row(v) = phi.row(u) + s.sign(h) * forms.row(s.edge(h));
        queue.push_back(v);
      }
      h = s.next_around(h);
    } while (h != h0);
  }
  return phi;
}

Eigen::MatrixXcd periodic_potentials(const Surface& s, const Eigen::MatrixXd& forms) {
  const Eigen::MatrixXd phi = integrate_potentials(s, forms, 0);
  Eigen::MatrixXcd z(phi.rows(), phi.cols());
  for (Index j = 0; j < phi.cols(); ++j)
    for (Index v = 0; v < phi.rows(); ++v) z(v, j) = std::polar(1.0, kTwoPi * phi(v, j));
  return z;
}

Eigen::MatrixXd decode_forms(const Surface& s, const Eigen::MatrixXcd& z) {
  if (z.rows() != s.num_vertices())
    throw InputError("decode_forms: field has " + std::to_string(z.rows()) + " rows, the surface has " +
                     std::to_string(s.num_vertices()) + " vertices");
  Eigen::MatrixXd forms(s.num_edges(), z.cols());
  for (Index j = 0; j < z.cols(); ++j)
    for (Index e = 0; e < s.num_edges(); ++e) {
      const std::complex<double> p = z(s.E()(e, 0), j), q = z(s.E()(e, 1), j);
      forms(e, j) = (p == 0.0 || q == 0.0) ? 0.0 : std::arg(q * std::conj(p)) / kTwoPi;
    }
  return forms;
}

}  // namespace homap
