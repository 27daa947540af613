#pragma once
// Input maps A -> B (Sec. 5.4–5.5, 6.1). Every kind implements one interface: carry complex vertex fields
// of A onto B's vertices. Adding a kind means adding one InputMap subclass and its reader.
#include <Eigen/Core>
#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

#include "homap/surface.h"

namespace homap {

/// A point on a triangle: (1 − u − v)·p0 + u·p1 + v·p2 with p_k = corner k of face `face` in file order.
struct SurfacePoint {
  Index face = -1;
  double u = 0, v = 0;
};

/// Statistics a map reports about itself and its transport.
struct TransportStats {
  std::string kind;                ///< "vtpm", "v2v", "landmarks", "samples", "fmap", "softmap", "projection"
  Index samples = 0;               ///< correspondences used (point maps) or non-empty rows (operator maps)
  Index clamped = 0;               ///< barycentric coordinates clamped into the triangle on reading
  Index filled = 0;                ///< B vertices filled by harmonic least squares (operator maps)
  Index near_zero = 0;             ///< B vertices whose transported value had near-zero modulus
};

class InputMap {
 public:
  virtual ~InputMap() = default;
  /// Transports k complex fields on A (|V_A| x k) to unit-modulus fields on B (|V_B| x k). Vertices where the
  /// transported value has near-zero modulus are left at 0 and counted in stats.near_zero.
  virtual Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const = 0;
};

/// Point correspondences (pa, pb): B's fields are the least-squares minimizer of Σ |z(pb) − z(pa)|² +
/// w ‖Δz‖² (barycentric on both sides, area-weighted cotan Laplacian), one CHOLMOD factorization for all fields.
struct Correspondences {
  std::vector<SurfacePoint> on_a, on_b;
};

struct TransportOptions {
  double smoothness_weight = 1e-3;  ///< w
};

std::unique_ptr<InputMap> make_correspondence_map(const Surface& a, const Surface& b, Correspondences pairs,
                                                  std::string kind, Index clamped = 0,
                                                  const TransportOptions& options = {});

/// Decoded images f(B_A): transports the periodic potentials of A's forms and decodes them on B's edges.
Eigen::MatrixXd transport_forms(const Surface& a, const Surface& b, const Eigen::MatrixXd& forms_on_a,
                                const InputMap& map, TransportStats& stats);

}  // namespace homap
