#pragma once
// Shared pieces of the transports (private to the maps stage).
#include <Eigen/Core>
#include <vector>

#include "homap/maps.h"
#include "homap/operators.h"

namespace homap::maps_detail {

/// w · L M̃⁻¹ L on B, with M̃ the lumped mass of B scaled to unit total area.
SparseMatrix smoothness_term(const Surface& b, double weight);

/// Solves K x = rhs for complex rhs as real and imaginary parts in one block solve.
Eigen::MatrixXcd solve_complex(const PositiveDefiniteSolver& K, const Eigen::MatrixXcd& rhs);

/// Marks rows (vertices) with any entry below `eps` in modulus.
std::vector<char> near_zero_rows(const Eigen::MatrixXcd& z, double eps);

/// Scales every entry to unit modulus; entries below `eps` become 0. Returns the number of rows with such an
/// entry.
Index normalize_to_unit(Eigen::MatrixXcd& z, double eps);

/// Operator maps: keeps z (unit-modulus) where !bad and replaces the bad rows by the minimizer of
/// Σ_good |z(v) − z_v|² + w‖Δz‖², normalized. Sets stats.filled and stats.near_zero. Throws NumericalError
/// when every vertex is bad.
/// `smoothness` is smoothness_term(b, options.smoothness_weight).
void fill_harmonically(const SparseMatrix& smoothness, Eigen::MatrixXcd& z, const std::vector<char>& bad,
                       const TransportOptions& options, TransportStats& stats);

/// InputError unless the fields have one row per vertex of A.
void check_fields(Index vertices_of_a, const Eigen::MatrixXcd& fields_on_a, const std::string& kind);

}  // namespace homap::maps_detail
