#pragma once
// Shortest root-to-root arcs on a surface cut along earlier loops, in a prescribed homology class: Dijkstra (A*
// with the surface distance back to the root as bound) on the homology cover, states (vertex, ∮ η).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cut_graph/period_mesh.h"
#include "cut_graph/work_mesh.h"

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
  /// Only vertex-simple loops: an arc is never extended to a vertex already on it (its projection to the
  /// surface, whatever the periods). Each (vertex, periods) state then keeps up to `paths_per_state` distinct
  /// arcs (the shortest found), since the shortest arc to a state may be blocked by itself later on.
  bool simple = false;
  int paths_per_state = 4;
  /// Loops longer than this are not searched (a simple search without a simple solution would otherwise
  /// enumerate simple arcs up to the budget); a simple search that exceeds max_states gives up (std::nullopt).
  double max_length = std::numeric_limits<double>::infinity();
  std::string what;                          ///< names the search in errors
};

struct ArcResult {
  std::vector<Index> loop;  ///< root, v_1, ..., v_k (root not repeated)
  double length = 0;
  std::size_t states = 0;
};

/// The shortest loop root -> out spoke -> ... -> in spoke -> root through unblocked vertices with the
/// requested periods; std::nullopt when none exists. NumericalError when the state budget is exceeded.
/// With `simple`, the shortest vertex-simple such loop found by the bounded multi-label search (a label-setting
/// search with at most paths_per_state arcs per state: exact when that bound is never hit, a heuristic otherwise;
/// the result is always simple).
std::optional<ArcResult> shortest_arc(const WorkMesh& m, const ArcQuery& query);

}  // namespace homap::cut_detail
