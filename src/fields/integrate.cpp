// Edge paths from vertex sequences and halfedge lists, and 1-forms integrated along them.
#include <cmath>
#include <string>

#include "homap/error.h"
#include "homap/fields.h"

namespace homap {

Path path_from_vertices(const Surface& s, const std::vector<Index>& vertices, bool closed, const std::string& what) {
  const Index n = Index(vertices.size());
  for (Index i = 0; i < n; ++i)
    if (vertices[i] < 0 || vertices[i] >= s.num_vertices())
      throw InputError(what + ": position " + std::to_string(i) + " has vertex " + std::to_string(vertices[i]) +
                       ", but the surface has " + std::to_string(s.num_vertices()) + " vertices");
  if (closed && n < 2) throw InputError(what + ": a closed loop needs at least 2 vertices, got " + std::to_string(n));
  Path path;
  const Index steps = closed ? n : n - 1;
  for (Index i = 0; i < steps; ++i) {
    const Index u = vertices[i], v = vertices[(i + 1) % n];
    const Index h = s.find_halfedge(u, v);
    if (h < 0)
      throw InputError(what + ": position " + std::to_string(i) + ": vertices " + std::to_string(u) + " and " +
                       std::to_string(v) + " are not joined by an edge");
    path.push_back(h);
  }
  return path;
}

void check_halfedge_path(const Surface& s, const Path& halfedges, bool closed, const std::string& what) {
  for (size_t i = 0; i < halfedges.size(); ++i)
    if (halfedges[i] < 0 || halfedges[i] >= s.num_halfedges())
      throw InputError(what + ": position " + std::to_string(i) + " has halfedge " + std::to_string(halfedges[i]) +
                       ", but the surface has " + std::to_string(s.num_halfedges()) + " halfedges (3 per face)");
  for (size_t i = 0; i + 1 < halfedges.size(); ++i)
    if (s.head(halfedges[i]) != s.tail(halfedges[i + 1]))
      throw InputError(what + ": halfedge " + std::to_string(halfedges[i]) + " at position " + std::to_string(i) +
                       " ends at vertex " + std::to_string(s.head(halfedges[i])) + ", but the next one starts at " +
                       std::to_string(s.tail(halfedges[i + 1])));
  if (closed && !halfedges.empty() && s.head(halfedges.back()) != s.tail(halfedges.front()))
    throw InputError(what + ": the loop does not close: it ends at vertex " + std::to_string(s.head(halfedges.back())) +
                     " and starts at " + std::to_string(s.tail(halfedges.front())));
}

Eigen::RowVectorXd integrate_along(const Surface& s, const Eigen::MatrixXd& forms, const Path& halfedges) {
  if (forms.rows() != s.num_edges())
    throw InputError("1-form has " + std::to_string(forms.rows()) + " values, the surface has " +
                     std::to_string(s.num_edges()) + " edges (one value per edge)");
  check_halfedge_path(s, halfedges, false, "path");
  Eigen::RowVectorXd total = Eigen::RowVectorXd::Zero(forms.cols());
  for (const Index h : halfedges) {
    const Index e = s.edge(h);
    if (!forms.row(e).allFinite()) throw InputError("1-form: edge " + std::to_string(e) + " has a non-finite value");
    total += s.sign(h) * forms.row(e);
  }
  return total;
}

}  // namespace homap
