#pragma once
// A refined surface carrying integer closed 1-cochains (the period cochains η of the side's basis) through
// edge splits, so that classes of loops on the refined mesh are read in the original basis.
#include <Eigen/Core>
#include <vector>

#include "homap/cut_graph.h"
#include "homap/paths.h"

namespace homap::cut_detail {

using RowMajorXi = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct PeriodMesh {
  RefinedSurface mesh;
  RowMajorXi eta;  ///< |E| x 2g, on edges oriented low -> high vertex index
  const Surface& surface() const { return mesh.surface; }
  /// η along halfedge h.
  Eigen::VectorXi along(Index h) const {
    return mesh.surface.sign(h) * eta.row(mesh.surface.edge(h)).transpose();
  }
};

/// The unrefined surface with the dense η of `cochains`.
PeriodMesh period_mesh(const Surface& s, const PeriodCochains& cochains);

/// Splits every flagged edge (|E| flags) at its midpoint and re-triangulates the faces around it. Old vertices
/// keep their indices; η is carried exactly (each new edge gets the difference of a potential of η inside its
/// parent face). Returns m unchanged when nothing is flagged. Throws NumericalError if the result is not a
/// valid Surface (a triangle sharper than limits::kMinAngle).
/// `midpoints`, when set, receives the new vertex of every split edge of m (-1 for the others).
PeriodMesh split_edges(const PeriodMesh& m, const std::vector<char>& split, std::vector<Index>* midpoints = nullptr);

/// (Σ η)_k along a closed vertex sequence (closing edge included).
Eigen::VectorXi loop_periods(const PeriodMesh& m, const std::vector<Index>& loop);

}  // namespace homap::cut_detail
