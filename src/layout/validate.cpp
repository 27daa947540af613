// Checks of a layout on A: nodes and edges in range, given paths simple and disjoint except at shared nodes.
#include <fmt/format.h>

#include <map>

#include "homap/error.h"
#include "homap/layout.h"
#include "layout/names.h"

namespace homap {

void validate_layout(const Layout& layout, const Surface& a) {
  const std::string& src = layout.source;
  if (layout.nodes.empty() || layout.edges.empty()) throw InputError(fmt::format("{}: a layout needs nodes and edges", src));
  std::vector<int> node_of(a.num_vertices(), -1);
  for (std::size_t i = 0; i < layout.nodes.size(); ++i) {
    const Index v = layout.nodes[i];
    if (v < 0 || v >= a.num_vertices())
      throw InputError(fmt::format("{}: node {}: vertex {} out of range ({} has {} vertices)",
                                   layout_detail::node_name(layout, i), i, v, a.source(), a.num_vertices()));
    if (node_of[v] >= 0)
      throw InputError(fmt::format("{}: node {} repeats vertex {} of node {}", layout_detail::node_name(layout, i), i,
                                   v, node_of[v]));
    node_of[v] = int(i);
  }
  std::vector<int> owner(a.num_vertices(), -1);  // the edge whose path's interior holds the vertex
  std::map<Index, int> edge_owner;               // mesh edge -> layout edge
  for (std::size_t k = 0; k < layout.edges.size(); ++k) {
    const LayoutEdge& e = layout.edges[k];
    const std::string name = layout_detail::edge_name(layout, int(k));
    const int count = int(layout.nodes.size());
    if (e.from < 0 || e.from >= count || e.to < 0 || e.to >= count)
      throw InputError(fmt::format("{}: node out of range ({} nodes)", name, count));
    if (e.from == e.to) throw InputError(fmt::format("{}: an edge from a node to itself", name));
    if (e.path.empty()) continue;
    if (e.path.size() < 2 || e.path.front() != layout.nodes[e.from] || e.path.back() != layout.nodes[e.to])
      throw InputError(fmt::format("{}: the path must run from vertex {} to vertex {}", name, layout.nodes[e.from],
                                   layout.nodes[e.to]));
    for (std::size_t i = 0; i < e.path.size(); ++i) {
      const Index v = e.path[i];
      if (v < 0 || v >= a.num_vertices())
        throw InputError(fmt::format("{}: path vertex {} out of range ({} has {} vertices)", name, v, a.source(),
                                     a.num_vertices()));
      if (i + 1 < e.path.size()) {
        const Index h = a.find_halfedge(v, e.path[i + 1]);
        if (h < 0)
          throw InputError(fmt::format("{}: the path is not a path of edges of A: vertices {} and {} are not adjacent",
                                       name, v, e.path[i + 1]));
        const auto [it, inserted] = edge_owner.emplace(a.edge(h), int(k));
        if (!inserted && it->second == int(k))
          throw InputError(fmt::format("{}: the path uses the edge {}–{} twice", name, v, e.path[i + 1]));
        if (!inserted)
          throw InputError(fmt::format("{} and {}: the given paths share the edge {}–{} of A", layout_detail::edge_name(layout, it->second),
                                       name, v, e.path[i + 1]));
      }
      if (i == 0 || i + 1 == e.path.size()) continue;
      if (node_of[v] >= 0)
        throw InputError(fmt::format("{}: the path passes through node {} (vertex {})", name, node_of[v], v));
      if (owner[v] == int(k)) throw InputError(fmt::format("{}: the path visits vertex {} twice", name, v));
      if (owner[v] >= 0)
        throw InputError(fmt::format("{} and {}: the given paths cross or touch at vertex {} of A",
                                     layout_detail::edge_name(layout, owner[v]), name, v));
      owner[v] = int(k);
    }
  }
}

}  // namespace homap
