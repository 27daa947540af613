#pragma once
// A PositiveDefiniteSolver tuned for many numeric factorizations of one sparsity pattern (private to homap).
#include <memory>

#include "homap/operators.h"

namespace homap::operators_detail {

/// PositiveDefiniteSolver(A) with a costlier analysis for cheaper refactorize() calls: METIS nested dissection
/// from 20k unknowns (instead of 100k) and larger relaxed supernodes. Worth it from a few refactorizations on
/// (the point-map fits' cross-validation; measured in docs/transport.md, "Cost"). Throws like the constructor.
std::unique_ptr<PositiveDefiniteSolver> refactorizing_solver(const SparseMatrix& A);

}  // namespace homap::operators_detail
