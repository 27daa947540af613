#pragma once
// Harmonic cohomology bases (Sec. 5.3) and their periodic encoding (Sec. 5.4).
#include <Eigen/Core>
#include <complex>

#include "homap/homology.h"

namespace homap {

/// 2g closed, co-closed (w.r.t. the cotan Hodge star) 1-forms dual to a homology basis:
/// ∮_{a_i} forms.col(j) = δ_ij. Values on edges oriented low -> high vertex index.
struct HarmonicBasis {
  Eigen::MatrixXd forms;               ///< |E| x 2g
  double closedness_residual = 0;      ///< max_f |d1 α|
  double coclosedness_residual = 0;    ///< max_v |d0ᵀ ⋆ α| / max_v Σ |⋆ α| at v (relative)
  double duality_residual = 0;         ///< max_ij |∮_{a_i} α_j − δ_ij|
};

/// One cotan-Laplacian Cholesky factorization solved for all 2g right-hand sides.
HarmonicBasis harmonic_basis(const Surface& s, const HomologyBasis& basis);

/// ∮_{loops_i} forms.col(j) for every loop and form (|loops| x #forms).
Eigen::MatrixXd loop_integrals(const Surface& s, const std::vector<Loop>& loops, const Eigen::MatrixXd& forms);

/// Potentials φ (|V| x k) integrated from `root` along a BFS spanning tree (φ(root) = 0).
Eigen::MatrixXd integrate_potentials(const Surface& s, const Eigen::MatrixXd& forms, Index root = 0);
/// Periodic potentials z = exp(2πiφ) of integral closed 1-forms (|V| x k), independent of tree and root up to
/// a constant phase.
Eigen::MatrixXcd periodic_potentials(const Surface& s, const Eigen::MatrixXd& forms);
/// Decodes complex vertex fields into 1-forms: α_pq = arg(z_q / z_p) / 2π on every edge p -> q (|E| x k).
/// Edges touching a zero value decode to 0.
Eigen::MatrixXd decode_forms(const Surface& s, const Eigen::MatrixXcd& z);

}  // namespace homap
