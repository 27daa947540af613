#pragma once
// Point location in a planar triangulation (a uniform grid of triangle bounding boxes).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "homap/surface.h"

namespace homap::homeo_detail {

struct Location {
  Index face = -1;
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();  ///< barycentric, clamped to >= 0, summing to 1
  double worst = 0;  ///< most negative barycentric coordinate before clamping (0 inside)
};

class TriangleLocator {
 public:
  TriangleLocator(const Eigen::MatrixX2d& uv, const std::vector<std::array<Index, 3>>& faces);
  /// The triangle containing p (the one with the largest smallest barycentric coordinate among those whose
  /// bounding box contains p); face -1 when p is outside every candidate's box.
  Location locate(const Eigen::Vector2d& p) const;

 private:
  const Eigen::MatrixX2d& uv_;
  const std::vector<std::array<Index, 3>>& faces_;
  Eigen::Vector2d low_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<Index> offset_, items_;
  int cell_x(double x) const;
  int cell_y(double y) const;
};

}  // namespace homap::homeo_detail
