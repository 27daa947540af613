#pragma once
// Geometric validation of a surface's coordinates (private to the surface stage).
#include <string>

#include "homap/surface.h"

namespace homap::surface_detail {

/// Throws InputError (prefixed by `where`) naming the first vertex with a coordinate beyond ±1e15, a mesh
/// smaller than 1e-15, or the first face with an angle below 1e-5 rad (homap/limits.h).
void check_geometry(const MatrixX3d& V, const MatrixX3i& F, const std::string& where);

}  // namespace homap::surface_detail
