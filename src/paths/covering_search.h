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
  /// Euclidean edge lengths, or `lengths` when given (checked: |E| finite values >= 0).
  explicit SurfaceGraph(const Surface& s, const std::vector<double>* lengths = nullptr);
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

/// One search of cover_search.
struct CoverSearchQuery {
  Index from = -1, to = -1;
  Eigen::VectorXi target_periods;           ///< the periods of the path sought
  std::vector<double> lower_bound_to_goal;  ///< surface distances to `to`
  std::vector<double> to_support;           ///< support_distances, or empty for the plain distance bound only
  std::vector<char> excluded;               ///< per vertex: not entered (except `from`/`to`)
  double length_bound = std::numeric_limits<double>::infinity();  ///< only shorter paths are found
  std::size_t max_states = 0;               ///< NumericalError beyond this many states, naming `what`
  std::string what;
  LoopSearchStats* stats = nullptr;
};

/// Shortest path from (from, 0) to (to, target_periods) on the cover, A* with the query's bounds. Returns
/// nullopt when no such path is shorter than `length_bound`.
std::optional<CoverSearchResult> cover_search(const Surface& s, const SurfaceGraph& graph,
                                              const PeriodCochains& cochains, const CoverSearchQuery& query);

/// Shortest closed loop from (start, 0) to (start, target_periods), by a bidirectional search that uses the cover's
/// deck symmetry (a single Dijkstra tree to half the loop length). Same contract as cover_search.
std::optional<CoverSearchResult> cover_loop_search(const Surface& s, const SurfaceGraph& graph,
                                                   const PeriodCochains& cochains, Index start,
                                                   const Eigen::VectorXi& target_periods,
                                                   const std::vector<char>& excluded, double length_bound,
                                                   std::size_t max_states, const std::string& what,
                                                   LoopSearchStats* stats);

}  // namespace homap::detail
