// A side's partial layout embedding: stars and cyclic orders at the nodes, edge splits that keep the paths
// valid and leave room for the next one, and placing one path (with repairs).
#include "layout/embedding.h"

#include <fmt/format.h>

#include <algorithm>

#include "homap/error.h"

namespace homap::layout_detail {
namespace {

constexpr int kMaxRepairs = 12;
constexpr int kMaxRoomRounds = 8;

std::vector<char> path_edges(const Embedding& e) {
  const Surface& s = e.surface();
  std::vector<char> on(s.num_edges(), 0);
  for (const auto& path : e.paths)
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Index h = s.find_halfedge(path[i], path[i + 1]);
      if (h < 0) throw NumericalError(fmt::format("layout on {}: a path uses a pair of vertices that is not an edge", e.name));
      on[s.edge(h)] = 1;
    }
  return on;
}

}  // namespace

Star node_star(const Embedding& e, int node) {
  const Surface& s = e.surface();
  const Index v = e.nodes[node];
  Star star;
  const Index h0 = s.vertex_halfedge(v);
  Index h = h0;
  do {
    star.spokes.push_back(s.head(h));
    h = s.next_around(h);
  } while (h != h0);
  star.code.assign(star.spokes.size(), 0);
  for (std::size_t k = 0; k < e.paths.size(); ++k) {
    const auto& path = e.paths[k];
    if (path.empty()) continue;
    for (std::size_t i = 0; i < star.spokes.size(); ++i) {
      if (e.edge_from[k] == node && star.spokes[i] == path[1]) star.code[i] = int(k) + 1;
      if (e.edge_to[k] == node && star.spokes[i] == path[path.size() - 2]) star.code[i] = -(int(k) + 1);
    }
  }
  return star;
}

std::vector<int> node_rotation(const Embedding& e, int node) {
  std::vector<int> ends;
  for (int c : node_star(e, node).code)
    if (c != 0) ends.push_back(c);
  if (!ends.empty()) std::rotate(ends.begin(), std::max_element(ends.begin(), ends.end()), ends.end());
  return ends;
}

std::vector<char> used_vertices(const Embedding& e) {
  std::vector<char> used(e.surface().num_vertices(), 0);
  for (Index v : e.nodes) used[v] = 1;
  for (const auto& path : e.paths)
    for (Index v : path) used[v] = 1;
  return used;
}

void split(Embedding& e, const std::vector<char>& edges) {
  std::vector<Index> mid;
  cut_detail::PeriodMesh refined = cut_detail::split_edges(e.pm, edges, &mid);
  const Surface& old = e.surface();
  for (auto& path : e.paths) {
    if (path.empty()) continue;
    std::vector<Index> out{path[0]};
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Index m = mid[old.edge(old.find_halfedge(path[i], path[i + 1]))];
      if (m >= 0) out.push_back(m);
      out.push_back(path[i + 1]);
    }
    path = std::move(out);
  }
  e.pm = std::move(refined);
}

void make_room(Embedding& e) {
  for (int round = 0; round < kMaxRoomRounds; ++round) {
    const Surface& s = e.surface();
    const std::vector<char> used = used_vertices(e), on_path = path_edges(e);
    std::vector<char> flags(s.num_edges(), 0);
    bool any = false;
    for (Index k = 0; k < s.num_edges(); ++k)
      if (!on_path[k] && used[s.E()(k, 0)] && used[s.E()(k, 1)]) flags[k] = 1, any = true;
    for (int node = 0; node < int(e.nodes.size()); ++node) {
      const Star star = node_star(e, node);
      const std::size_t d = star.spokes.size();
      for (std::size_t i = 0; i < d; ++i)
        if (star.code[i] != 0 && star.code[(i + 1) % d] != 0) {
          // The face (node, spoke i, spoke i+1): splitting its far edge puts a new spoke between the two ends.
          const Index h = s.find_halfedge(e.nodes[node], star.spokes[i]);
          flags[s.edge(Surface::next(h))] = 1;
          any = true;
        }
    }
    if (!any) return;
    split(e, flags);
  }
  throw NumericalError(fmt::format("layout on {} ({}): the refinement around the paths did not settle in {} rounds",
                                   e.name, e.surface().source(), kMaxRoomRounds));
}

std::vector<Index> sector_spokes(const Star& star, int after) {
  std::vector<Index> out;
  const std::size_t d = star.spokes.size();
  if (after == 0) {
    for (std::size_t i = 0; i < d; ++i)
      if (star.code[i] == 0) out.push_back(star.spokes[i]);
    return out;
  }
  const auto it = std::find(star.code.begin(), star.code.end(), after);
  if (it == star.code.end()) throw NumericalError(fmt::format("layout: edge end {} is not at its node", after));
  for (std::size_t i = std::size_t(it - star.code.begin()) + 1; star.code[i % d] == 0; ++i) out.push_back(star.spokes[i % d]);
  return out;
}

int predecessor(const std::vector<int>& rotation, const std::vector<char>& placed, int code) {
  const int n = int(rotation.size());
  const int at = int(std::find(rotation.begin(), rotation.end(), code) - rotation.begin());
  if (at == n) throw NumericalError(fmt::format("layout: edge end {} missing from the node's cyclic order", code));
  for (int j = 1; j < n; ++j) {
    const int c = rotation[(at - j + n) % n];
    if (placed[std::size_t(std::abs(c) - 1)]) return c;
  }
  return 0;
}

void place_path(Embedding& e, const PathRequest& request, const std::string& what) {
  const int k = request.edge;
  const int from = e.edge_from[k], to = e.edge_to[k];
  std::vector<char> avoided;
  for (int attempt = 0;; ++attempt) {
    make_room(e);
    const Surface& s = e.surface();
    std::vector<char> blocked = used_vertices(e);
    avoided.resize(s.num_vertices(), 0);
    for (Index v = 0; v < s.num_vertices(); ++v) blocked[v] = blocked[v] || avoided[v];
    const std::vector<Index> out = sector_spokes(node_star(e, from), request.out_after);
    const std::vector<Index> in = sector_spokes(node_star(e, to), request.in_after);
    const auto path = shortest_node_path(e.pm, e.nodes[from], e.nodes[to], out, in, blocked,
                                         request.constrained ? &request.periods : nullptr, request.max_states, what);
    if (!path)
      throw NumericalError(fmt::format("{}: no path {} the paths placed so far{}{}", what,
                                       request.constrained ? "in the required class avoids" : "avoids",
                                       request.out_after || request.in_after
                                           ? " between the sectors that reproduce A's cyclic order at its nodes"
                                           : "",
                                       attempt ? fmt::format(" (after {} repairs)", attempt) : ""));
    std::vector<int> count(s.num_vertices(), 0);
    std::vector<Index> repeated;
    for (Index v : *path)
      if (++count[v] == 2) repeated.push_back(v);
    if (repeated.empty()) {
      e.paths[k] = *path;
      return;
    }
    if (attempt >= kMaxRepairs)
      throw NumericalError(fmt::format("{}: the shortest path in the required class is still not simple after {} "
                                       "repairs",
                                       what, attempt));
    // Keep the repeated vertices out (a slit of the cut surface, which keeps the class realizable) and open
    // corridors beside them.
    std::vector<char> flags(s.num_edges(), 0);
    for (Index v : repeated) {
      avoided[v] = 1;
      const Index h0 = s.vertex_halfedge(v);
      Index h = h0;
      do {
        flags[s.edge(h)] = 1;
        h = s.next_around(h);
      } while (h != h0);
    }
    split(e, flags);
  }
}

}  // namespace homap::layout_detail
