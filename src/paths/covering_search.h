#pragma once
// Dijkstra / A* on the homology cover: states (vertex, period vector ∮η ∈ Z^{2g}). Internal to the paths stage.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "homap/paths.h"

namespace homap::detail {

/// Outgoing halfedges of every vertex in CSR form and edge lengths, built once per surface.
struct SurfaceGraph {
  explicit SurfaceGraph(const Surface& s);
  std::vector<Index> out_offset, out_halfedge;
  std::vector<double> edge_length;
};

/// Plain Dijkstra distances on the surface graph from one vertex (used as the A* lower bound).
std::vector<double> surface_distances(const Surface& s, const SurfaceGraph& graph, Index source);

struct CoverSearchResult {
  Path path;
  double length = 0;
  std::size_t states = 0;  ///< covering-graph states created
};

/// Shortest path from (from, 0) to (to, target_periods) on the cover. `lower_bound_to_goal` are surface distances
/// to `to`. Vertices flagged in `excluded` are not entered (except `from`/`to`). Returns nullopt when no such
/// path is shorter than `length_bound`. Throws NumericalError after `max_states` states, naming `what`.
std::optional<CoverSearchResult> cover_search(const Surface& s, const SurfaceGraph& graph,
                                              const PeriodCochains& cochains, Index from, Index to,
                                              const Eigen::VectorXi& target_periods,
                                              const std::vector<double>& lower_bound_to_goal,
                                              const std::vector<char>& excluded, double length_bound,
                                              std::size_t max_states, const std::string& what);

}  // namespace homap::detail
