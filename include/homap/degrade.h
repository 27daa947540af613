#pragma once
// Controlled degradation of a point map (Sec. 6.2, Fig. 12): draw samples of a dense map, keep a subset,
// permute some images (outliers), displace the images along straightest geodesics (noise). Deterministic for
// a seed, on every platform (own random numbers, no std:: distributions).
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "homap/maps.h"
#include "homap/surface.h"

namespace homap {

/// A straightest geodesic traced across triangles: from `start`, in the tangent `direction` (projected into
/// start's face plane), for arc length `length`. Crossing an edge unfolds the next triangle about it, so
/// the path keeps its angle with every edge it crosses (Polthier and Schmies 1998). A path that hits a vertex
/// exactly passes it on one side. Throws InputError for a start off the surface, a direction with no
/// component in the face plane, a negative or non-finite length.
struct GeodesicTrace {
  SurfacePoint end;
  double length = 0;   ///< arc length traced (= requested, unless a zero-area face stopped it)
  Index crossings = 0; ///< edges crossed
};
GeodesicTrace trace_geodesic(const Surface& s, const SurfacePoint& start, const Eigen::Vector3d& direction,
                             double length);

struct DegradeOptions {
  /// Correspondences drawn uniformly without replacement from the input (all of them if there are fewer).
  Index samples = 2400;
  /// Of those, keep this many (uniform subset); nullopt keeps all.
  std::optional<Index> keep;
  /// Fraction of the kept samples whose images are permuted among themselves, with no image left in place
  /// (a random cyclic permutation), so exactly round(outliers · kept) samples are wrong.
  double outliers = 0;
  /// Every image moves along a straightest geodesic of arc length noise · diag(B) in a uniformly random
  /// tangent direction.
  double noise = 0;
  std::uint64_t seed = 0;
};

/// The degraded correspondences, in the order drawn. The three degradations apply in the order keep,
/// outliers, noise. Throws InputError for an empty input, samples or keep < 1, keep > samples, outliers outside
/// [0, 1] or noise outside [0, 10] (diagonals), naming the option. A map with fewer correspondences than
/// `samples` gives all of them (keep then applies to those).
Correspondences degrade_correspondences(const Surface& a, const Surface& b, const Correspondences& dense,
                                        const DegradeOptions& options);

}  // namespace homap
