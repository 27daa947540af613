#include "cut_graph/period_mesh.h"

#include <fmt/format.h>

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

namespace {

// New-face corners refer to their parent face: 0..2 a parent corner, 3..5 the midpoint of parent edge k - 3
// (from corner k - 3 to corner k - 2).
using Pattern = std::array<int, 3>;

std::vector<Pattern> patterns(const std::array<bool, 3>& split) {
  const int count = int(split[0]) + int(split[1]) + int(split[2]);
  if (count == 0) return {{0, 1, 2}};
  if (count == 3) return {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};
  if (count == 1) {
    const int k = split[0] ? 0 : split[1] ? 1 : 2;
    return {{k, 3 + k, (k + 2) % 3}, {3 + k, (k + 1) % 3, (k + 2) % 3}};
  }
  const int u = !split[0] ? 0 : !split[1] ? 1 : 2;  // the unsplit edge
  const int k = (u + 1) % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  return {{3 + k, k1, 3 + k1}, {k, 3 + k, 3 + k1}, {k, 3 + k1, k2}};
}

}  // namespace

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
  std::vector<std::array<Index, 3>> faces;
  std::vector<Index> original_face;
  std::vector<Eigen::Matrix3d> coordinates;
  std::vector<int> potential;  // per new face corner: η potential inside the parent face (n values)
  faces.reserve(std::size_t(s.num_faces()) + 2 * added.size());
  for (Index f = 0; f < s.num_faces(); ++f) {
    std::array<bool, 3> is_split;
    std::array<Index, 6> vertex;
    std::array<Eigen::VectorXi, 6> phi;
    std::array<Eigen::RowVector3d, 6> bary;
    for (int k = 0; k < 3; ++k) {
      const Index h = 3 * f + k;
      is_split[k] = split[s.edge(h)] != 0;
      vertex[k] = s.tail(h);
      bary[k] = m.mesh.corner_coordinates[f].row(k);
    }
    phi[0] = Eigen::VectorXi::Zero(n);
    phi[1] = m.along(3 * f);
    phi[2] = phi[1] + m.along(3 * f + 1);
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      vertex[3 + k] = mid[s.edge(3 * f + k)];
      // The midpoint takes the potential of the edge's higher-index end: the same rule from both faces.
      phi[3 + k] = vertex[k] > vertex[k1] ? phi[k] : phi[k1];
      bary[3 + k] = 0.5 * (bary[k] + bary[k1]);
    }
    for (const Pattern& p : patterns(is_split)) {
      faces.push_back({vertex[p[0]], vertex[p[1]], vertex[p[2]]});
      original_face.push_back(m.mesh.original_face[f]);
      Eigen::Matrix3d c;
      for (int j = 0; j < 3; ++j) {
        c.row(j) = bary[p[j]];
        potential.insert(potential.end(), phi[p[j]].data(), phi[p[j]].data() + n);
      }
      coordinates.push_back(c);
    }
  }
  MatrixX3i F(Index(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(Index(f), k) = faces[f][k];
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
  out.eta = RowMajorXi::Zero(r.num_edges(), n);
  for (Index h = 0; h < r.num_halfedges(); ++h) {
    if (r.sign(h) < 0) continue;
    const int* tail = potential.data() + std::size_t(h) * n;
    const int* head = potential.data() + std::size_t(3 * Surface::face(h) + (h % 3 + 1) % 3) * n;
    for (int k = 0; k < n; ++k) out.eta(r.edge(h), k) = head[k] - tail[k];
  }
  return out;
}

}  // namespace homap::cut_detail
