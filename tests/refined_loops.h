#pragma once
// Reading classes of loops on refined meshes back on the original surface, independently of the cochains the
// refinement carries (header-only; shared by the cut graph, homeomorphism and layout tests).
#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "homap/cut_graph.h"
#include "homap/homology.h"
#include "homap/paths.h"

namespace homap::test {

/// Shortest edge path between two vertices (Dijkstra on edge lengths), as halfedges.
inline Path shortest_edge_path(const Surface& s, Index from, Index to) {
  std::vector<double> dist(s.num_vertices(), std::numeric_limits<double>::infinity());
  std::vector<Index> via(s.num_vertices(), -1);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.emplace(0.0, from);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (v == to) break;
    if (d > dist[v]) continue;
    const Index h0 = s.vertex_halfedge(v);
    Index h = h0;
    do {
      const double dw = d + s.edge_length(s.edge(h));
      if (dw < dist[s.head(h)]) dist[s.head(h)] = dw, via[s.head(h)] = h, queue.emplace(dw, s.head(h));
      h = s.next_around(h);
    } while (h != h0);
  }
  Path path;
  for (Index v = to; v != from; v = s.tail(via[v])) path.push_back(via[v]);
  std::reverse(path.begin(), path.end());
  return path;
}

/// The class of each closed vertex sequence of `mesh` read on the ORIGINAL surface: its vertices snapped to the
/// nearest corner of their original face, consecutive ones joined by shortest paths, homology_coordinates in
/// `basis`. Column k = class of loop k.
inline MatrixXi classes_on_original(const RefinedSurface& mesh, const std::vector<std::vector<Index>>& loops,
                                    const Surface& original, const HomologyBasis& basis) {
  MatrixXi out(basis.intersection_form.rows(), Index(loops.size()));
  for (std::size_t k = 0; k < loops.size(); ++k) {
    std::vector<Index> snapped;
    for (Index v : loops[k]) {
      const SurfacePoint p = mesh.original_point_of_vertex(v);
      const double w[3] = {1 - p.u - p.v, p.u, p.v};
      const Index c = original.F()(p.face, int(std::max_element(w, w + 3) - w));
      if (snapped.empty() || snapped.back() != c) snapped.push_back(c);
    }
    while (snapped.size() > 1 && snapped.back() == snapped.front()) snapped.pop_back();
    Loop loop;
    for (std::size_t i = 0; i < snapped.size(); ++i) {
      const Path piece = shortest_edge_path(original, snapped[i], snapped[(i + 1) % snapped.size()]);
      loop.insert(loop.end(), piece.begin(), piece.end());
    }
    out.col(Index(k)) = homology_coordinates(original, basis, loop);
  }
  return out;
}

}  // namespace homap::test
