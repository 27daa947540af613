#pragma once
// Discrete exterior calculus operators on a Surface and the sparse Cholesky backend (CHOLMOD).
// Conventions: the cotan Laplacian is positive semi-definite (L = d0ᵀ ⋆1 d0), as in geometry-central.
#include <Eigen/Sparse>
#include <memory>

#include "homap/surface.h"

namespace homap {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// d0: |E| x |V|, (d0 φ)_e = φ(E(e,1)) - φ(E(e,0)).
SparseMatrix exterior_derivative0(const Surface& s);
/// d1: |F| x |E|, (d1 α)_f = sum of α over the face's three halfedges (with edge signs).
SparseMatrix exterior_derivative1(const Surface& s);
/// Diagonal of the cotan Hodge star on 1-forms: w_e = (cot α_e + cot β_e) / 2 (finite: Surface admits no
/// angle below 1e-5 rad).
Eigen::VectorXd cotan_edge_weights(const Surface& s);
/// Cotan Laplacian d0ᵀ diag(w) d0 (|V| x |V|, positive semi-definite, constants in its kernel).
SparseMatrix cotan_laplacian(const Surface& s);
/// Lumped (barycentric) vertex areas.
Eigen::VectorXd lumped_mass(const Surface& s);

/// Sparse symmetric positive-definite solver (CHOLMOD supernodal LLᵀ; reads the lower triangle only). Factor once,
/// solve many right-hand sides. Fill-reducing ordering: AMD below 100k unknowns, METIS nested dissection above.
/// Throws NumericalError if the matrix is not square, has non-finite entries, is not positive definite, or CHOLMOD
/// runs out of memory.
class PositiveDefiniteSolver {
 public:
  /// Once: one or a few factorizations. Many: many refactorize() calls of one pattern (the point-map fits'
  /// cross-validation): a costlier analysis (METIS from 20k unknowns, larger relaxed supernodes) for cheaper
  /// numeric factorizations (docs/transport.md, "Cost").
  enum class Reuse { Once, Many };
  explicit PositiveDefiniteSolver(const SparseMatrix& A, Reuse reuse = Reuse::Once);
  ~PositiveDefiniteSolver();
  PositiveDefiniteSolver(const PositiveDefiniteSolver&) = delete;
  PositiveDefiniteSolver& operator=(const PositiveDefiniteSolver&) = delete;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;
  /// Factorizes a matrix with the same sparsity pattern as the constructor's (explicit zeros count), reusing its
  /// ordering and symbolic analysis. Throws NumericalError like the constructor (and for another size).
  void refactorize(const SparseMatrix& A);
  Index size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace homap
