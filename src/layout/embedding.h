#pragma once
// One side's partial layout embedding: the refined surface with its period cochains, the node vertices and the
// paths placed so far, and the edge splits that keep room for the next path. Internal to the layout stage.
#include <optional>
#include <string>
#include <vector>

#include "cut_graph/period_mesh.h"

namespace homap::layout_detail {

struct Embedding {
  cut_detail::PeriodMesh pm;
  std::vector<Index> nodes;
  std::vector<int> edge_from, edge_to;    ///< per layout edge: node indices
  std::vector<std::vector<Index>> paths;  ///< per layout edge; empty until placed
  std::string name;                       ///< "A" or "B", for messages
  const Surface& surface() const { return pm.surface(); }
};

/// The node's neighbours counter-clockwise and, per spoke, the placed edge end on it: +(k+1) where edge k
/// leaves the node, −(k+1) where it arrives, 0 for none.
struct Star {
  std::vector<Index> spokes;
  std::vector<int> code;
};
Star node_star(const Embedding& e, int node);

/// The placed edge ends at a node counter-clockwise (codes as in Star), starting with the largest code.
std::vector<int> node_rotation(const Embedding& e, int node);

/// Per vertex: a node or on a placed path.
std::vector<char> used_vertices(const Embedding& e);

/// Splits the flagged edges (edge_split semantics of cut_detail::split_edges) and inserts the midpoints of
/// split path edges into the paths, so that the embedding stays valid.
void split(Embedding& e, const std::vector<char>& edges);

/// Splits every edge off the paths whose two ends are used (a chord of the cut surface), and every edge
/// between consecutive edge ends at a node that have no free spoke between them, until every such sector has
/// one: afterwards every spoke of a node without an edge end is an unused vertex.
void make_room(Embedding& e);

/// Where a new edge end may go at a node: the free spokes after the end `after` counter-clockwise, up to the
/// next end (after = 0: every free spoke).
std::vector<Index> sector_spokes(const Star& star, int after);

/// For the new edge end `code` at a node whose full cyclic order is `rotation` (codes of all edges), the end
/// among the placed ones (`placed[k]` for edge k) that it follows counter-clockwise; 0 when none is placed.
int predecessor(const std::vector<int>& rotation, const std::vector<char>& placed, int code);

struct PathRequest {
  int edge = -1;
  int out_after = 0, in_after = 0;  ///< sectors at the from and to node (sector_spokes)
  bool constrained = false;
  Eigen::VectorXi periods;  ///< when constrained: Σ η along the path
  std::size_t max_states = 0;
};

/// Places the shortest path of the request on the cut surface (make_room first), repairing when the shortest
/// one is not simple: its repeated vertices are kept out of the next search and the edges around them split,
/// up to a fixed number of rounds. Throws NumericalError starting with `what` when there is no such path or
/// none is simple.
void place_path(Embedding& e, const PathRequest& request, const std::string& what);

/// The shortest path from `from` (through one of `out_spokes`) to `to` (through one of `in_spokes`) whose
/// interior avoids `blocked`, with Σ η = *periods when given (a search on the homology cover) or any periods
/// (plain Dijkstra). A* with the surface distance to `to`. NumericalError beyond max_states states.
std::optional<std::vector<Index>> shortest_node_path(const cut_detail::PeriodMesh& pm, Index from, Index to,
                                                     const std::vector<Index>& out_spokes,
                                                     const std::vector<Index>& in_spokes,
                                                     const std::vector<char>& blocked,
                                                     const Eigen::VectorXi* periods, std::size_t max_states,
                                                     const std::string& what);

/// Σ η along placed path k (from its `from` to its `to` node).
Eigen::VectorXi path_periods(const Embedding& e, int k);
/// Σ η along a cycle of layout edges given as signed codes (+(k+1) = edge k forward, −(k+1) backward).
Eigen::VectorXi cycle_periods(const Embedding& e, const std::vector<int>& codes);

/// Throws NumericalError (prefixed with `what`) unless every path runs along edges from its from node to its
/// to node, is simple, avoids the other nodes, and shares no vertex (but end nodes) or edge with another path.
void verify_paths(const Embedding& e, const std::string& what);

}  // namespace homap::layout_detail
