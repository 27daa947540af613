#pragma once
// Exact integer lattice helpers for the symplectic matching solver: checked arithmetic, exact unimodular
// inverse, LLL in a quadratic metric and fixed-radius enumeration of lattice points (Fincke–Pohst).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace homap::matching_detail {

using i64 = std::int64_t;
using i128 = __int128;
using MatrixXl = Eigen::Matrix<i64, Eigen::Dynamic, Eigen::Dynamic>;
using VectorXl = Eigen::Matrix<i64, Eigen::Dynamic, 1>;

/// Every stored lattice entry stays below this bound, so products fit in 63 bits and sums of up to 2^64
/// products fit in 128 bits.
inline constexpr i64 kEntryLimit = i64{1} << 31;

/// Narrows a 128-bit intermediate to a stored entry; throws NumericalError beyond kEntryLimit.
i64 narrow(i128 value);

/// Exact A·B (every entry checked against kEntryLimit).
MatrixXl multiply(const MatrixXl& A, const MatrixXl& B);

/// Exact inverse of an integer matrix with det ±1, or nullopt if |det| != 1 (including singular).
std::optional<MatrixXl> unimodular_inverse(const MatrixXl& A);

/// LLL-reduces the columns of B (an integer basis) in the metric xᵀ G x (delta in (1/4, 1)).
void lll_reduce(MatrixXl& B, const Eigen::MatrixXd& G, double delta = 0.99);

/// Calls emit(y, q) for every integer y with q = (y − y*)ᵀ RᵀR (y − y*) <= radius (R upper triangular, positive
/// diagonal; q as accumulated by the search, up to rounding). Stops and returns false once more than max_visits
/// search nodes were visited, or once `stop` (polled every 1024 visits) returns true.
bool enumerate_ball(const Eigen::MatrixXd& R, const Eigen::VectorXd& ystar, double radius, long long max_visits,
                    const std::function<void(const std::vector<i64>&, double)>& emit, long long* visits = nullptr,
                    const std::function<bool()>& stop = {});

/// Schnorr–Euchner search for the integer y minimizing (y − y*)ᵀ RᵀR (y − y*) among those that `accept`,
/// with squared distance < radius (the radius shrinks to each accepted point). Returns the squared
/// distance (y in `best`), or +inf if no accepted point lies inside the radius. Returns NaN once more than
/// max_visits nodes were visited or `stop` (polled every 1024 visits) returns true.
double closest_point(const Eigen::MatrixXd& R, const Eigen::VectorXd& ystar, double radius, long long max_visits,
                     const std::function<bool(const std::vector<i64>&)>& accept, std::vector<i64>& best,
                     long long* visits = nullptr, const std::function<bool()>& stop = {});

/// A symplectic basis of an integer antisymmetric unimodular form: unimodular U with U Ω Uᵀ = J
/// (J = [[0, I], [−I, 0]]), by exact congruence reduction (symplectic Gram–Schmidt with Euclid).
/// Throws NumericalError if Ω is not antisymmetric unimodular or an entry would exceed kEntryLimit.
MatrixXl symplectic_basis(const MatrixXl& omega);

}  // namespace homap::matching_detail
