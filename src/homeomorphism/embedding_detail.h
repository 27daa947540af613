#pragma once
// Shared by the Tutte embedding and its smoothing: signed areas, and the interior solve for given edge weights.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "homap/homeomorphism.h"
#include "homap/operators.h"

namespace homap::homeo_detail {

inline double signed_area(const Eigen::MatrixX2d& uv, const std::array<Index, 3>& f) {
  const Eigen::Vector2d a = uv.row(f[0]), b = uv.row(f[1]), c = uv.row(f[2]);
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// Area of the regular 4g-gon with corners on the unit circle (`sides` = 4g).
inline double polygon_area(int sides) { return 0.5 * sides * std::sin(2 * M_PI / sides); }

/// Sets e.non_positive and e.min_area_ratio from e.uv.
inline void update_area_statistics(DiskEmbedding& e, int sides) {
  const double polygon = polygon_area(sides);
  e.non_positive = 0;
  e.min_area_ratio = std::numeric_limits<double>::infinity();
  for (const auto& f : e.disk.faces) {
    const double area = signed_area(e.uv, f);
    if (!(area > 0)) ++e.non_positive;
    e.min_area_ratio = std::min(e.min_area_ratio, area / polygon);
  }
}

/// Per disk face, the weight of its side k (from corner k to corner k + 1). An interior edge's weight is the sum
/// over its two faces.
using SideWeights = std::vector<std::array<double, 3>>;

/// Solves for the interior vertices of a disk with its boundary fixed: each interior vertex the weighted average
/// of its neighbours (L_II x_I = -L_IB x_B with L the weighted graph Laplacian). Positive weights make L_II
/// positive definite and, for a convex boundary without chords, the result a bijection (Floater 2003). The
/// factorization's symbolic analysis is kept between solves (the pattern does not change).
class InteriorSolver {
 public:
  explicit InteriorSolver(const CutDisk& disk);
  /// Writes the interior rows of uv (its boundary rows are read). Throws NumericalError for non-positive or
  /// non-finite weights.
  void solve(const SideWeights& weights, Eigen::MatrixX2d& uv);

 private:
  const CutDisk& disk_;
  std::vector<Index> unknown_;
  Index interior_ = 0;
  std::unique_ptr<PositiveDefiniteSolver> solver_;
};

}  // namespace homap::homeo_detail
