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

/// Plain Dijkstra distances on the surface graph from the nearest of `sources` (used for A* lower bounds).
std::vector<double> surface_distances(const Surface& s, const SurfaceGraph& graph, const std::vector<Index>& sources);
inline std::vector<double> surface_distances(const Surface& s, const SurfaceGraph& graph, Index source) {
  return surface_distances(s, graph, std::vector<Index>{source});
}

/// Greedy vertex cover of supp η_k: every path whose η_k-period changes passes through one of these vertices.
std::vector<Index> support_vertex_cover(const Surface& s, const PeriodCochains& c, int k);

/// d(v, C_k) for every vertex v and period index k (|V| x 2g, row-major), C_k = support_vertex_cover(k).
/// A path from v to the goal that still has to change its η_k-period passes through C_k, so it is at least
/// d(v, C_k) + d(C_k, goal) long: a consistent A* bound (one endpoint of every support edge lies in C_k).
std::vector<double> support_distances(const Surface& s, const SurfaceGraph& graph, const PeriodCochains& c);

struct CoverSearchResult {
  Path path;
  double length = 0;
  std::size_t states = 0;  ///< covering-graph states created
};

/// Shortest path from (from, 0) to (to, target_periods) on the cover. `lower_bound_to_goal` are surface distances
/// to `to`; `to_support` is support_distances (or empty to use only the plain distance bound). Vertices flagged in `excluded` are not entered (except `from`/`to`). Returns nullopt when no such
/// path is shorter than `length_bound`. Throws NumericalError after `max_states` states, naming `what`.
std::optional<CoverSearchResult> cover_search(const Surface& s, const SurfaceGraph& graph,
                                              const PeriodCochains& cochains, Index from, Index to,
                                              const Eigen::VectorXi& target_periods,
                                              const std::vector<double>& lower_bound_to_goal,
                                              const std::vector<double>& to_support,
                                              const std::vector<char>& excluded, double length_bound,
                                              std::size_t max_states, const std::string& what,
                                              LoopSearchStats* stats);

/// Shortest closed loop from (start, 0) to (start, target_periods), by a bidirectional search that uses the cover's
/// deck symmetry (a single Dijkstra tree to half the loop length). Same contract as cover_search.
std::optional<CoverSearchResult> cover_loop_search(const Surface& s, const SurfaceGraph& graph,
                                                   const PeriodCochains& cochains, Index start,
                                                   const Eigen::VectorXi& target_periods,
                                                   const std::vector<char>& excluded, double length_bound,
                                                   std::size_t max_states, const std::string& what,
                                                   LoopSearchStats* stats);

}  // namespace homap::detail
