#include "cut_graph/period_mesh.h"

#include <fmt/format.h>

#include "cut_graph/split_pattern.h"
#include "homap/error.h"

namespace homap {

SurfacePoint RefinedSurface::original_point(Index f, const Eigen::Vector3d& w) const {
  const Eigen::Vector3d b = corner_coordinates[f].transpose() * w;
  return SurfacePoint{original_face[f], b[1], b[2]};
}

SurfacePoint RefinedSurface::original_point_of_vertex(Index v) const {
  const Index h = surface.vertex_halfedge(v);
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  w[h % 3] = 1;
  return original_point(Surface::face(h), w);
}

RefinedSurface unrefined(const Surface& s) {
  RefinedSurface r{s, s.num_vertices(), {}, {}};
  r.original_face.resize(s.num_faces());
  r.corner_coordinates.assign(s.num_faces(), Eigen::Matrix3d::Identity());
  for (Index f = 0; f < s.num_faces(); ++f) r.original_face[f] = f;
  return r;
}

}  // namespace homap

namespace homap::cut_detail {

PeriodMesh period_mesh(const Surface& s, const PeriodCochains& c) {
  PeriodMesh m{unrefined(s), RowMajorXi::Zero(s.num_edges(), c.intersection_form.rows())};
  for (Index e = 0; e < s.num_edges(); ++e)
    for (Index t = c.offset[e]; t < c.offset[e + 1]; ++t) m.eta(e, c.index[t]) += c.value[t];
  return m;
}

Eigen::VectorXi loop_periods(const PeriodMesh& m, const std::vector<Index>& loop) {
  Eigen::VectorXi p = Eigen::VectorXi::Zero(m.eta.cols());
  const Surface& s = m.surface();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Index h = s.find_halfedge(loop[i], loop[(i + 1) % loop.size()]);
    if (h < 0) throw NumericalError("cut graph: a loop uses a pair of vertices that is not an edge");
    p += m.along(h);
  }
  return p;
}

PeriodMesh split_edges(const PeriodMesh& m, const std::vector<char>& split, std::vector<Index>* midpoints) {
  const Surface& s = m.surface();
  const int n = int(m.eta.cols());
  std::vector<Index> mid(s.num_edges(), -1);
  std::vector<Eigen::Vector3d> added;
  Index next = s.num_vertices();
  for (Index e = 0; e < s.num_edges(); ++e)
    if (split[e]) {
      mid[e] = next++;
      added.push_back(0.5 * (s.position(s.E()(e, 0)) + s.position(s.E()(e, 1))));
    }
  if (midpoints) *midpoints = mid;
  if (added.empty()) return m;

  MatrixX3d V(next, 3);
  V.topRows(s.num_vertices()) = s.V();
  for (std::size_t i = 0; i < added.size(); ++i) V.row(s.num_vertices() + Index(i)) = added[i].transpose();
  // Per new face: its parent face and corner pattern (η on its edges is read from the parent afterwards).
  const std::size_t capacity = std::size_t(s.num_faces()) + 4 * added.size();
  std::vector<Index> parent;
  std::vector<Pattern> pattern;
  MatrixX3i F(Index(capacity), 3);
  std::vector<Index> original_face;
  std::vector<Eigen::Matrix3d> coordinates;
  parent.reserve(capacity), pattern.reserve(capacity), original_face.reserve(capacity), coordinates.reserve(capacity);
  for (Index f = 0; f < s.num_faces(); ++f) {
    std::array<bool, 3> is_split;
    std::array<Index, 6> vertex;
    std::array<Eigen::RowVector3d, 6> bary;
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      is_split[k] = split[s.edge(h)] != 0;
      vertex[k] = s.tail(h);
      bary[k] = m.mesh.corner_coordinates[f].row(k);
    }
    for (int k = 0; k < 3; ++k) {
      vertex[3 + k] = mid[s.edge(3 * f + k)];
      bary[3 + k] = 0.5 * (bary[k] + bary[(k + 1) % 3]);
    }
    for (const Pattern& p : patterns(is_split)) {
      const Index nf = Index(parent.size());
      for (int j = 0; j < 3; ++j) F(nf, j) = vertex[p[j]];
      parent.push_back(f), pattern.push_back(p);
      original_face.push_back(m.mesh.original_face[f]);
      Eigen::Matrix3d c;
      for (int j = 0; j < 3; ++j) c.row(j) = bary[p[j]];
      coordinates.push_back(c);
    }
  }
  F.conservativeResize(Index(parent.size()), 3);
  Surface refined = [&] {
    try {
      return Surface(std::move(V), std::move(F), s.source());
    } catch (const InputError& e) {
      throw NumericalError(fmt::format("cut graph: refining {} made an invalid mesh: {}", s.source(), e.what()));
    }
  }();
  PeriodMesh out{RefinedSurface{std::move(refined), m.mesh.original_vertices, std::move(original_face),
                                std::move(coordinates)},
                 RowMajorXi()};
  const Surface& r = out.mesh.surface;
  out.eta.resize(r.num_edges(), n);
  // Potential of η inside parent face f at a pattern corner: 0 at corner 0, summed along the face's halfedges;
  // a midpoint takes the potential of its edge's higher-index end (the same rule from both faces).
  std::vector<int> phi_tail(n), phi_head(n);
  auto potential = [&](Index f, int code, std::vector<int>& phi) {
    int c = code;
    if (code >= 3) {
      const int k = code - 3, k1 = (k + 1) % 3;
      c = s.tail(3 * f + k) > s.tail(3 * f + k1) ? k : k1;
    }
    std::fill(phi.begin(), phi.end(), 0);
    for (int j = 0; j < c; ++j) {
      const Index h = 3 * f + j;
      const int sign = s.sign(h);
      const int* row = m.eta.row(s.edge(h)).data();
      for (int k = 0; k < n; ++k) phi[k] += sign * row[k];
    }
  };
  for (Index h = 0; h < r.num_halfedges(); ++h) {
    if (r.sign(h) < 0) continue;
    const Index nf = Surface::face(h), f = parent[nf];
    const Pattern& p = pattern[nf];
    if (p == Pattern{0, 1, 2}) {  // an unsplit face: the same edge as in m, oriented the same way
      out.eta.row(r.edge(h)) = m.eta.row(s.edge(3 * f + h % 3));
      continue;
    }
    potential(f, p[h % 3], phi_tail);
    potential(f, p[(h % 3 + 1) % 3], phi_head);
    for (int k = 0; k < n; ++k) out.eta(r.edge(h), k) = phi_head[k] - phi_tail[k];
  }
  return out;
}

}  // namespace homap::cut_detail
