#include "homap/surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <string>

#include "common/union_find.h"
#include "surface/geometry_check.h"
#include "homap/error.h"

namespace homap {
namespace {

std::string prefix(const std::string& source) { return source.empty() ? std::string() : source + ": "; }

// Outgoing halfedges grouped by tail vertex (CSR), so that twins are found by scanning a vertex's fan; their
// heads are stored alongside so that the scan reads one contiguous run instead of the faces.
struct OutgoingIndex {
  std::vector<Index> offset, halfedges, heads;
  OutgoingIndex(const MatrixX3i& F, Index n) : offset(n + 1, 0), halfedges(3 * F.rows()), heads(3 * F.rows()) {
    const Index m = Index(F.rows());
    for (int k = 0; k < 3; ++k)
      for (Index f = 0; f < m; ++f) ++offset[F(f, k) + 1];
    std::partial_sum(offset.begin(), offset.end(), offset.begin());
    std::vector<Index> fill(offset.begin(), offset.end() - 1);
    for (Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) {
        const Index i = fill[F(f, k)]++;
        halfedges[i] = 3 * f + k;
        heads[i] = F(f, (k + 1) % 3);
      }
  }
};

}  // namespace

Surface::Surface(MatrixX3d V, MatrixX3i F, std::string source)
    : V_(std::move(V)), F_(std::move(F)), source_(std::move(source)) {
  const std::string where = prefix(source_);
  const Index n = num_vertices(), m = num_faces();
  if (n == 0) throw InputError(where + "the surface has no vertices");
  if (m == 0) throw InputError(where + "the surface has no faces");
  for (Index v = 0; v < n; ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(V_(v, c)))
        throw InputError(where + "vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (Index f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k)
      if (F_(f, k) < 0 || F_(f, k) >= n)
        throw InputError(where + "face " + std::to_string(f) + " refers to vertex " + std::to_string(F_(f, k)) +
                         ", out of range [0, " + std::to_string(n) + ")");
    if (F_(f, 0) == F_(f, 1) || F_(f, 1) == F_(f, 2) || F_(f, 0) == F_(f, 2))
      throw InputError(where + "face " + std::to_string(f) + " is degenerate (repeated vertex " +
                       std::to_string(F_(f, 0) == F_(f, 1) || F_(f, 0) == F_(f, 2) ? F_(f, 0) : F_(f, 1)) + ")");
  }
  {
    std::vector<char> used(n, 0);
    for (Index f = 0; f < m; ++f)
      for (int k = 0; k < 3; ++k) used[F_(f, k)] = 1;
    for (Index v = 0; v < n; ++v)
      if (!used[v])
        throw InputError(where + "vertex " + std::to_string(v) +
                         " is isolated (in no face); remove unreferenced vertices first");
  }

  const Index nh = 3 * m;
  const OutgoingIndex out(F_, n);
  // For each halfedge u->v: the same-direction and opposite-direction halfedges on {u, v}.
  opposite_.assign(nh, -1);
  std::vector<Index> same_direction(nh, -1);
  Index boundary_halfedges = 0, first_boundary = -1;
  for (Index h = 0; h < nh; ++h) {
    const Index u = tail(h), v = head(h);
    Index twins = 0, sames = 0;
    for (Index i = out.offset[v]; i < out.offset[v + 1]; ++i)
      if (out.heads[i] == u) {
        ++twins;
        opposite_[h] = out.halfedges[i];
      }
    for (Index i = out.offset[u]; i < out.offset[u + 1]; ++i)
      if (out.heads[i] == v && out.halfedges[i] != h) {
        ++sames;
        same_direction[h] = out.halfedges[i];
      }
    if (twins + sames + 1 > 2)
      throw InputError(where + "edge (" + std::to_string(std::min(u, v)) + ", " + std::to_string(std::max(u, v)) +
                       ") is non-manifold: it is shared by " + std::to_string(twins + sames + 1) +
                       " faces (first: face " + std::to_string(face(h)) + ")");
    if (twins + sames == 0) {
      ++boundary_halfedges;
      if (first_boundary < 0) first_boundary = h;
    }
  }
  // Non-manifold vertices: the corners at a vertex, joined across its incident edges, must form one fan.
  // Checked before boundary and orientation, which both presume a manifold vertex. Needs no orientation.
  {
    UnionFind corners(nh);  // corner h = the corner of face(h) at tail(h)
    for (Index h = 0; h < nh; ++h) {
      const Index g = opposite_[h] >= 0 ? opposite_[h] : same_direction[h];
      if (g < 0) continue;
      const bool reversed = opposite_[h] >= 0;  // g runs head(h) -> tail(h)
      corners.unite(h, reversed ? next(g) : g);           // corners at tail(h)
      corners.unite(next(h), reversed ? g : next(g));     // corners at head(h)
    }
    for (Index v = 0; v < n; ++v) {
      Index fans = 0;
      for (Index i = out.offset[v]; i < out.offset[v + 1]; ++i)
        fans += corners.find(out.halfedges[i]) == out.halfedges[i];
      if (fans > 1)
        throw InputError(where + "vertex " + std::to_string(v) + " is non-manifold: its " +
                         std::to_string(out.offset[v + 1] - out.offset[v]) + " faces form " + std::to_string(fans) +
                         " fans (the surface touches itself there)");
    }
  }

  if (boundary_halfedges > 0) {
    // Boundary loops = connected components of the boundary edge graph.
    UnionFind uf(n);
    std::vector<char> on_boundary(n, 0);
    for (Index h = 0; h < nh; ++h)
      if (opposite_[h] < 0 && same_direction[h] < 0) {
        uf.unite(tail(h), head(h));
        on_boundary[tail(h)] = on_boundary[head(h)] = 1;
      }
    Index loops = 0;
    for (Index v = 0; v < n; ++v) loops += on_boundary[v] && uf.find(v) == v;
    throw InputError(where + "the surface has boundary (" + std::to_string(loops) + " boundary loop" +
                     (loops == 1 ? "" : "s") + ", " + std::to_string(boundary_halfedges) +
                     " boundary edges; first: edge (" + std::to_string(tail(first_boundary)) + ", " +
                     std::to_string(head(first_boundary)) + ") of face " + std::to_string(face(first_boundary)) +
                     "); only closed surfaces are supported");
  }

  // Faces adjacent through edges; orientation parity 1 where the two faces traverse the edge the same way.
  auto neighbour = [&](Index h) { return opposite_[h] >= 0 ? opposite_[h] : same_direction[h]; };
  {
    std::vector<int> flip(m, -1);
    Index components = 0;
    for (Index start = 0; start < m; ++start) {
      if (flip[start] >= 0) continue;
      ++components;
      flip[start] = 0;
      std::queue<Index> queue;
      queue.push(start);
      while (!queue.empty()) {
        const Index f = queue.front();
        queue.pop();
        for (int k = 0; k < 3; ++k) {
          const Index h = 3 * f + k, g = neighbour(h);
          const int want = flip[f] ^ (opposite_[h] < 0 ? 1 : 0);
          const Index nf = face(g);
          if (flip[nf] < 0) {
            flip[nf] = want;
            queue.push(nf);
          } else if (flip[nf] != want) {
            throw InputError(where + "the surface is non-orientable (orientation conflict across edge (" +
                             std::to_string(tail(h)) + ", " + std::to_string(head(h)) + ") between faces " +
                             std::to_string(f) + " and " + std::to_string(nf) + ")");
          }
        }
      }
    }
    if (components > 1)
      throw InputError(where + "the surface has " + std::to_string(components) +
                       " connected components; homap needs one connected surface");
    Index flipped = 0, first_flipped = -1;
    for (Index f = 0; f < m; ++f)
      if (flip[f]) {
        ++flipped;
        if (first_flipped < 0) first_flipped = f;
      }
    if (flipped > 0) {
      const bool minority_is_flipped = 2 * flipped <= m;
      Index example = first_flipped;
      if (!minority_is_flipped)
        for (Index f = 0; f < m; ++f)
          if (!flip[f]) {
            example = f;
            break;
          }
      throw InputError(where + "the surface is orientable but its faces are inconsistently oriented: face " +
                       std::to_string(example) + " and " +
                       std::to_string((minority_is_flipped ? flipped : m - flipped) - 1) +
                       " other faces must be flipped to agree with the rest");
    }
  }

  halfedge_of_vertex_.assign(n, -1);
  for (Index v = 0; v < n; ++v) halfedge_of_vertex_[v] = out.halfedges[out.offset[v]];

  // Edges, in order of first appearance, oriented from the lower to the higher vertex index.
  edge_of_halfedge_.assign(nh, -1);
  halfedge_of_edge_.clear();
  halfedge_of_edge_.reserve(nh / 2);
  for (Index h = 0; h < nh; ++h) {
    if (edge_of_halfedge_[h] >= 0) continue;
    const Index e = Index(halfedge_of_edge_.size());
    edge_of_halfedge_[h] = edge_of_halfedge_[opposite_[h]] = e;
    halfedge_of_edge_.push_back(tail(h) < head(h) ? h : opposite_[h]);
  }
  E_.resize(Index(halfedge_of_edge_.size()), 2);
  for (Index e = 0; e < num_edges(); ++e) {
    E_(e, 0) = tail(halfedge_of_edge_[e]);
    E_(e, 1) = head(halfedge_of_edge_[e]);
  }
  if (euler_characteristic() % 2 != 0 || euler_characteristic() > 2)
    throw NumericalError(where + "internal: Euler characteristic " + std::to_string(euler_characteristic()) +
                         " of a closed orientable surface");
  surface_detail::check_geometry(V_, F_, where);
}

Index Surface::find_halfedge(Index u, Index v) const {
  const Index h0 = halfedge_of_vertex_[u];
  Index h = h0;
  do {
    if (head(h) == v) return h;
    h = next_around(h);
  } while (h != h0);
  return -1;
}

Index Surface::degree(Index v) const {
  const Index h0 = halfedge_of_vertex_[v];
  Index h = h0, d = 0;
  do {
    ++d;
    h = next_around(h);
  } while (h != h0);
  return d;
}

Eigen::Vector3d Surface::face_normal(Index f) const {
  const Eigen::Vector3d n =
      (position(F_(f, 1)) - position(F_(f, 0))).cross(position(F_(f, 2)) - position(F_(f, 0)));
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double Surface::face_area(Index f) const {
  return 0.5 * (position(F_(f, 1)) - position(F_(f, 0))).cross(position(F_(f, 2)) - position(F_(f, 0))).norm();
}

double Surface::edge_length(Index e) const { return (position(E_(e, 1)) - position(E_(e, 0))).norm(); }

double Surface::bounding_box_diagonal() const {
  return (V_.colwise().maxCoeff() - V_.colwise().minCoeff()).norm();
}

}  // namespace homap
