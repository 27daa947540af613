// Coordinates and triangle shapes that the cotan operators and the closest-point queries can trust.
#include "surface/geometry_check.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "homap/error.h"
#include "homap/limits.h"

namespace homap::surface_detail {
namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

}  // namespace

void check_geometry(const MatrixX3d& V, const MatrixX3i& F, const std::string& where) {
  for (Index v = 0; v < Index(V.rows()); ++v)
    for (int c = 0; c < 3; ++c)
      if (std::abs(V(v, c)) > limits::kMaxCoordinate)
        throw InputError(where + "vertex " + std::to_string(v) + " has coordinate " + number(V(v, c)) +
                         ", beyond the supported ±" + number(limits::kMaxCoordinate) + " (rescale the mesh)");
  const double extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  if (!(extent >= limits::kMinExtent))
    throw InputError(where + "the mesh is " + number(extent) + " across (bounding-box diagonal), below the supported " +
                     number(limits::kMinExtent) + " (rescale the mesh)");
  // |cot θ| <= 1/tan(kMinAngle) for every corner, i.e. kMinAngle <= θ <= π − kMinAngle.
  const double max_cot = 1 / std::tan(limits::kMinAngle);
  for (Index f = 0; f < Index(F.rows()); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d o = V.row(F(f, k)).transpose();
      const Eigen::Vector3d a = V.row(F(f, (k + 1) % 3)).transpose() - o, b = V.row(F(f, (k + 2) % 3)).transpose() - o;
      const double sine = a.cross(b).norm(), cosine = a.dot(b);
      if (sine > 0 && std::abs(cosine) <= max_cot * sine) continue;
      const std::string angle = number(std::atan2(sine, cosine));
      throw InputError(where + "face " + std::to_string(f) + " is degenerate: " +
                       (sine > 0 ? "its angle at vertex " + std::to_string(F(f, k)) + " is " + angle + " rad"
                                 : std::string("it has zero area (its corners are collinear)")) +
                       "; every angle must be between " + number(limits::kMinAngle) + " and pi - " +
                       number(limits::kMinAngle) + " rad for the cotan Laplacian (remesh or remove slivers)");
    }
}

}  // namespace homap::surface_detail
