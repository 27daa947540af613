#pragma once
// Small analytic meshes for tests (header-only, no dependency beyond homap_surface).
#include <cmath>
#include <cstdlib>
#include <string>

#include "homap/surface.h"

namespace homap::test {

/// Torus of revolution (major radius R, minor radius r) on an nu x nv grid; vertex (i, j) = i * nv + j, where i
/// runs around the big circle (longitude direction) and j around the tube (meridian direction).
inline Surface grid_torus(int nu = 24, int nv = 12, double R = 2.0, double r = 0.7) {
  MatrixX3d V(nu * nv, 3);
  MatrixX3i F(2 * nu * nv, 3);
  const double tau = 2.0 * M_PI;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = tau * i / nu, b = tau * j / nv;
      V.row(i * nv + j) << (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b);
    }
  int f = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int p = i * nv + j, q = ((i + 1) % nu) * nv + j, pr = i * nv + (j + 1) % nv,
                qr = ((i + 1) % nu) * nv + (j + 1) % nv;
      F.row(f++) << p, q, qr;  // outward normals
      F.row(f++) << p, qr, pr;
    }
  return Surface(V, F, "grid_torus");
}

/// A smooth non-rigid deformation of s (same connectivity): the identity is a homeomorphism with known M = I.
inline Surface deformed(const Surface& s) {
  MatrixX3d V = s.V();
  const double d = s.bounding_box_diagonal();
  for (Index v = 0; v < V.rows(); ++v) {
    const double x = V(v, 0) / d, y = V(v, 1) / d;
    V(v, 2) += 0.15 * d * std::sin(3 * x) * std::cos(2 * y);
    V(v, 0) *= 1 + 0.3 * y;
  }
  return Surface(V, s.F(), s.source() + "-deformed");
}

/// Path of a shared-data file, or "" when ../shared/data is absent (tests then GTEST_SKIP with a message).
inline std::string shared_data(const std::string& relative) {
#ifdef HOMAP_SHARED_DATA
  const std::string path = std::string(HOMAP_SHARED_DATA) + "/" + relative;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
    return path;
  }
#endif
  return "";
}

#define HOMAP_REQUIRE_SHARED(var, rel)                                                      \
  const std::string var = ::homap::test::shared_data(rel);                                  \
  if (var.empty()) GTEST_SKIP() << "../shared/data/" << (rel) << " is absent; test skipped"

}  // namespace homap::test
