#pragma once
// Validation shared by the report and the exports: loops given as closed vertex sequences must lie on the mesh.
#include <string>
#include <vector>

#include "homap/error.h"
#include "homap/surface.h"

namespace homap::report_detail {

/// Throws InputError "<what> loop j position i: ..." when a vertex is out of range, a loop has fewer than 2
/// vertices, or two consecutive vertices (closing pair included) are not joined by an edge of `s`.
inline void check_vertex_loops(const Surface& s, const std::vector<std::vector<Index>>& loops,
                               const std::string& what) {
  for (size_t j = 0; j < loops.size(); ++j) {
    const auto& loop = loops[j];
    const std::string where = what + " loop " + std::to_string(j);
    if (loop.size() < 2)
      throw InputError(where + ": a closed loop needs at least 2 vertices, got " + std::to_string(loop.size()));
    for (size_t i = 0; i < loop.size(); ++i)
      if (loop[i] < 0 || loop[i] >= s.num_vertices())
        throw InputError(where + " position " + std::to_string(i) + ": vertex " + std::to_string(loop[i]) +
                         " out of range (mesh " + s.source() + " has " + std::to_string(s.num_vertices()) +
                         " vertices)");
    for (size_t i = 0; i < loop.size(); ++i) {
      const Index u = loop[i], v = loop[(i + 1) % loop.size()];
      if (s.find_halfedge(u, v) < 0)
        throw InputError(where + " position " + std::to_string(i) + ": vertices " + std::to_string(u) + " and " +
                         std::to_string(v) + " are not adjacent on " + s.source() +
                         " (is this the mesh the loops were computed on?)");
    }
  }
}

}  // namespace homap::report_detail
