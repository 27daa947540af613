#pragma once
// Procedural closed surfaces of any genus, for tests, benchmarks and the bundled example.
#include <cstdint>

#include "homap/surface.h"

namespace homap {

enum class SurfaceFamily {
  RingChain,        ///< g tori fused in a row (a "chain of rings"), smooth, like the paper's double torus
  PerforatedPlate,  ///< a thick rounded plate with g holes (looks different from RingChain at equal genus)
};

struct GenerateOptions {
  int genus = 2;                      ///< 1..16 (0 gives a sphere)
  Index target_vertices = 10000;      ///< the result has roughly this many vertices (1k .. 2M)
  SurfaceFamily family = SurfaceFamily::RingChain;
};

/// A clean closed surface of the requested genus; deterministic for the same options.
Surface generate_surface(const GenerateOptions& options);

}  // namespace homap
