// The layout's nodes on B: explicit vertices, the nearest vertex of each node's image point (refining B where
// two nodes would share one), or the nearest vertex in space.
#include <fmt/format.h>

#include <Eigen/LU>
#include <map>

#include "homap/error.h"
#include "layout/placement.h"

namespace homap::layout_detail {
namespace {

constexpr int kMaxSeparations = 24;

/// The vertex of the refined mesh nearest to a point of the original surface, within the refined face that
/// contains it.
Index nearest_refined_vertex(const RefinedSurface& r, const std::vector<std::vector<Index>>& faces_of,
                             const SurfacePoint& p) {
  const Eigen::Vector3d b(1 - p.u - p.v, p.u, p.v);
  Index best_face = faces_of[std::size_t(p.face)].front();
  Eigen::Vector3d best_w = Eigen::Vector3d::Zero();
  double best_min = -std::numeric_limits<double>::infinity();
  for (Index f : faces_of[std::size_t(p.face)]) {
    const Eigen::Vector3d w = r.corner_coordinates[std::size_t(f)].transpose().fullPivLu().solve(b);
    if (w.minCoeff() > best_min) best_min = w.minCoeff(), best_face = f, best_w = w;
  }
  Index k = 0;
  best_w.maxCoeff(&k);
  return r.surface.F()(best_face, k);
}

}  // namespace

std::vector<Index> place_nodes(cut_detail::PeriodMesh& pm, const Surface& a, const Layout& layout,
                               const LayoutOptions& options) {
  const Surface& b = pm.surface();
  const std::size_t n = layout.nodes.size();
  if (!options.node_vertices_b.empty() && !options.node_points_b.empty())
    throw InputError("layout: give the nodes on B as vertices or as points, not both");
  if (!options.node_vertices_b.empty()) {
    if (options.node_vertices_b.size() != n)
      throw InputError(fmt::format("layout: {} nodes on B for {} nodes on A", options.node_vertices_b.size(), n));
    std::map<Index, std::size_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const Index v = options.node_vertices_b[i];
      if (v < 0 || v >= b.num_vertices())
        throw InputError(fmt::format("layout: node {} on B: vertex {} out of range ({} has {} vertices)", i, v,
                                     b.source(), b.num_vertices()));
      const auto [it, inserted] = seen.emplace(v, i);
      if (!inserted) throw InputError(fmt::format("layout: nodes {} and {} on B are both vertex {}", it->second, i, v));
    }
    return options.node_vertices_b;
  }
  if (options.node_points_b.empty()) {
    std::vector<Index> out(n);
    std::map<Index, std::size_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
      (b.V().rowwise() - a.V().row(layout.nodes[i])).rowwise().squaredNorm().minCoeff(&out[i]);
      const auto [it, inserted] = seen.emplace(out[i], i);
      if (!inserted)
        throw InputError(fmt::format("layout: nodes {} and {} have the same nearest vertex {} on B; give the nodes "
                                     "on B (a map or explicit vertices)",
                                     it->second, i, out[i]));
    }
    return out;
  }
  if (options.node_points_b.size() != n)
    throw InputError(fmt::format("layout: {} node images on B for {} nodes", options.node_points_b.size(), n));
  const Index original_faces = b.num_faces();  // pm is still the unrefined B
  for (std::size_t i = 0; i < n; ++i) {
    const SurfacePoint& p = options.node_points_b[i];
    if (p.face < 0)
      throw InputError(fmt::format("layout: node {} (vertex {} of A) has no image on B", i, layout.nodes[i]));
    if (p.face >= original_faces)
      throw InputError(fmt::format("layout: node {}'s image lies on face {}, out of range", i, p.face));
    for (std::size_t j = 0; j < i; ++j) {
      const SurfacePoint& q = options.node_points_b[j];
      if (q.face == p.face && q.u == p.u && q.v == p.v)
        throw InputError(fmt::format("layout: nodes {} and {} have the same image on B", j, i));
    }
  }
  for (int round = 0;; ++round) {
    const RefinedSurface& r = pm.mesh;
    std::vector<std::vector<Index>> faces_of(static_cast<std::size_t>(original_faces));
    for (Index f = 0; f < r.surface.num_faces(); ++f) faces_of[std::size_t(r.original_face[std::size_t(f)])].push_back(f);
    std::vector<Index> out(n);
    std::map<Index, std::size_t> seen;
    std::vector<char> flags(r.surface.num_edges(), 0);
    bool shared = false;
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = nearest_refined_vertex(r, faces_of, options.node_points_b[i]);
      const auto [it, inserted] = seen.emplace(out[i], i);
      if (inserted) continue;
      shared = true;
      const Index h0 = r.surface.vertex_halfedge(out[i]);
      Index h = h0;
      do {
        flags[r.surface.edge(h)] = 1;
        h = r.surface.next_around(h);
      } while (h != h0);
    }
    if (!shared) return out;
    if (round >= kMaxSeparations)
      throw NumericalError(fmt::format("layout: the images of two nodes on B are still at one vertex after {} "
                                       "refinements",
                                       round));
    pm = cut_detail::split_edges(pm, flags);
  }
}

}  // namespace homap::layout_detail
