// Cutting a surface open along a set of edges: corners around a vertex stay together unless a cut edge
// separates them.
#include "common/union_find.h"
#include "homap/cut_graph.h"

namespace homap {

CutDisk cut_along(const Surface& s, const std::vector<char>& cut) {
  const Index nh = s.num_halfedges();
  UnionFind corners(nh);  // corner of halfedge h: its tail in its face
  for (Index h = 0; h < nh; ++h)
    if (!cut[s.edge(Surface::prev(h))]) corners.unite(h, s.next_around(h));
  CutDisk disk;
  std::vector<Index> copy_of_root(nh, -1), copy(nh, -1);
  for (Index h = 0; h < nh; ++h) {
    const Index r = corners.find(h);
    if (copy_of_root[r] < 0) {
      copy_of_root[r] = Index(disk.vertex.size());
      disk.vertex.push_back(s.tail(h));
    }
    copy[h] = copy_of_root[r];
  }
  disk.faces.resize(s.num_faces());
  for (Index f = 0; f < s.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) disk.faces[f][k] = copy[3 * f + k];
  Index cut_count = 0;
  for (Index e = 0; e < s.num_edges(); ++e) cut_count += cut[e] ? 1 : 0;
  disk.euler_characteristic = int(Index(disk.vertex.size()) - (s.num_edges() + cut_count) + s.num_faces());
  // Boundary: halfedges on cut edges, each followed by the next cut halfedge rotating clockwise at its head.
  std::vector<char> visited(nh, 0);
  for (Index h0 = 0; h0 < nh; ++h0) {
    if (!cut[s.edge(h0)] || visited[h0]) continue;
    ++disk.boundary_loops;
    Index h = h0;
    do {
      visited[h] = 1;
      if (disk.boundary_loops == 1) {
        disk.boundary.push_back(copy[h]);
        disk.boundary_halfedge.push_back(h);
      }
      Index g = Surface::next(h);
      while (!cut[s.edge(g)]) g = Surface::next(s.opposite(g));
      h = g;
    } while (h != h0 && !visited[h]);
    if (h != h0) ++disk.boundary_loops;  // not a closed walk: report as not a disk
  }
  return disk;
}

}  // namespace homap
