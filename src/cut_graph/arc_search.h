#pragma once
// Shortest root-to-root arcs on a surface cut along earlier loops, in a prescribed homology class: Dijkstra (A*
// with the surface distance back to the root as bound) on the homology cover, states (vertex, ∮ η).
#include <optional>
#include <string>
#include <vector>

#include "cut_graph/period_mesh.h"

namespace homap::cut_detail {

struct ArcQuery {
  Index root = -1;
  std::vector<Index> out_spokes, in_spokes;  ///< neighbours of the root the arc may leave to / return from
  /// Optional sector labels of the spokes (parallel to out_spokes / in_spokes): the arc must return through a
  /// spoke whose label differs from the one it left by. Each (vertex, periods) state then keeps the first two
  /// labels that reach it (enough for the constraint; the result can be slightly longer than the optimum).
  std::vector<int> out_labels, in_labels;
  std::vector<char> blocked;                 ///< vertices the arc may not pass through (the root included)
  Eigen::VectorXi target;                    ///< periods of the closed loop, unless free_class
  /// Accept any loop whose periods are linearly independent of `independent_of` (no target).
  bool free_class = false;
  std::vector<Eigen::VectorXi> independent_of;
  std::size_t max_states = 30'000'000;
  std::string what;                          ///< names the search in errors
};

struct ArcResult {
  std::vector<Index> loop;  ///< root, v_1, ..., v_k (root not repeated)
  double length = 0;
  std::size_t states = 0;
};

/// The shortest loop root -> out spoke -> ... -> in spoke -> root through unblocked vertices with the
/// requested periods; std::nullopt when none exists. NumericalError when the state budget is exceeded.
std::optional<ArcResult> shortest_arc(const PeriodMesh& m, const ArcQuery& query);

}  // namespace homap::cut_detail
