// Checks of an embedded layout and the periods of its paths and cycles.
#include <fmt/format.h>

#include <map>

#include "homap/error.h"
#include "layout/embedding.h"

namespace homap::layout_detail {

Eigen::VectorXi path_periods(const Embedding& e, int k) {
  const Surface& s = e.surface();
  const auto& path = e.paths[std::size_t(k)];
  Eigen::VectorXi p = Eigen::VectorXi::Zero(e.pm.eta.cols());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Index h = s.find_halfedge(path[i], path[i + 1]);
    if (h < 0) throw NumericalError(fmt::format("layout on {}: path {} uses a pair of vertices that is not an edge", e.name, k));
    p += e.pm.along(h);
  }
  return p;
}

Eigen::VectorXi cycle_periods(const Embedding& e, const std::vector<int>& codes) {
  Eigen::VectorXi p = Eigen::VectorXi::Zero(e.pm.eta.cols());
  for (int c : codes) p += (c > 0 ? 1 : -1) * path_periods(e, std::abs(c) - 1);
  return p;
}

void verify_paths(const Embedding& e, const std::string& what) {
  const Surface& s = e.surface();
  std::vector<int> node_of(s.num_vertices(), -1), owner(s.num_vertices(), -1);
  for (std::size_t i = 0; i < e.nodes.size(); ++i) node_of[e.nodes[i]] = int(i);
  std::map<Index, int> edge_owner;
  for (std::size_t k = 0; k < e.paths.size(); ++k) {
    const auto& path = e.paths[k];
    const auto fail = [&](const std::string& why) {
      throw NumericalError(fmt::format("{}: edge {} on {}: {}", what, k, e.name, why));
    };
    if (path.size() < 2 || path.front() != e.nodes[e.edge_from[k]] || path.back() != e.nodes[e.edge_to[k]])
      fail("the path does not run between its nodes");
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Index v = path[i];
      if (i + 1 < path.size()) {
        const Index h = s.find_halfedge(v, path[i + 1]);
        if (h < 0) fail(fmt::format("vertices {} and {} are not adjacent", v, path[i + 1]));
        const auto [it, inserted] = edge_owner.emplace(s.edge(h), int(k));
        if (!inserted) fail(fmt::format("shares the mesh edge {}–{} with edge {}", v, path[i + 1], it->second));
      }
      if (i == 0 || i + 1 == path.size()) continue;
      if (node_of[v] >= 0) fail(fmt::format("passes through node {}", node_of[v]));
      if (owner[v] >= 0) fail(fmt::format("meets edge {} at vertex {}", owner[v], v));
      owner[v] = int(k);
    }
  }
}

}  // namespace homap::layout_detail
