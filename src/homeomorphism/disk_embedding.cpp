// Tutte embedding of a cut disk onto the 4g-gon of its boundary word.
#include <fmt/format.h>

#include <cmath>

#include "homap/error.h"
#include "homap/homeomorphism.h"
#include "homap/operators.h"
#include "homeomorphism/embedding_detail.h"

namespace homap {
namespace {

using homeo_detail::signed_area;

/// Normalized arc length of every vertex along each loop (loop k: vertex i -> t in [0, 1), root at 0).
std::vector<std::vector<double>> loop_parameters(const Surface& s, const std::vector<std::vector<Index>>& loops) {
  std::vector<std::vector<double>> t;
  for (const auto& loop : loops) {
    std::vector<double> cumulative(loop.size() + 1, 0.0);
    for (std::size_t i = 0; i < loop.size(); ++i)
      cumulative[i + 1] = cumulative[i] + (s.position(loop[(i + 1) % loop.size()]) - s.position(loop[i])).norm();
    for (double& c : cumulative) c /= cumulative.back();
    cumulative.pop_back();
    t.push_back(std::move(cumulative));
  }
  return t;
}

}  // namespace

DiskEmbedding embed_disk(const LoopSystem& system) {
  const Surface& s = system.mesh.surface;
  std::vector<char> cut(s.num_edges(), 0);
  std::vector<std::vector<Index>> position_in_loop(system.loops.size());
  std::vector<int> loop_of(s.num_vertices(), -1), index_in_loop(s.num_vertices(), -1);
  for (std::size_t k = 0; k < system.loops.size(); ++k) {
    const auto& loop = system.loops[k];
    for (std::size_t i = 0; i < loop.size(); ++i) {
      cut[s.edge(s.find_halfedge(loop[i], loop[(i + 1) % loop.size()]))] = 1;
      if (i > 0) loop_of[loop[i]] = int(k), index_in_loop[loop[i]] = int(i);
    }
  }
  DiskEmbedding e{cut_along(s, cut), {}, 0, 0};
  const CutDisk& d = e.disk;
  const Index n = Index(d.vertex.size());
  const int sides = int(system.boundary_word.size());
  const auto t = loop_parameters(s, system.loops);
  e.uv = Eigen::MatrixX2d::Zero(n, 2);
  auto corner = [&](int j) {
    const double angle = 2 * M_PI * double(j % sides) / sides;
    return Eigen::Vector2d(std::cos(angle), std::sin(angle));
  };
  // Boundary, starting at the root copy where the side along loop 0 forward begins (as boundary_word).
  const std::size_t m = d.boundary.size();
  std::size_t start = m;
  for (std::size_t i = 0; i < m; ++i) {
    const Index h = d.boundary_halfedge[i];
    if (s.tail(h) == system.root && loop_of[s.head(h)] == 0 && index_in_loop[s.head(h)] == 1) start = i;
  }
  if (start == m) throw NumericalError("disk embedding: the boundary has no side along loop 0 forward");
  int side = -1;
  for (std::size_t i = 0; i < m; ++i) {
    const Index c = d.boundary[(start + i) % m];
    const Index v = d.vertex[c];
    Eigen::Vector2d p;
    if (v == system.root) {
      ++side;
      p = corner(side);
    } else {
      const int code = system.boundary_word[side];
      const int k = std::abs(code) - 1;
      if (loop_of[v] != k) throw NumericalError("disk embedding: a boundary vertex is not on its side's loop");
      const double tv = t[k][index_in_loop[v]];
      const double u = code > 0 ? tv : 1 - tv;
      p = corner(side) + u * (corner(side + 1) - corner(side));
    }
    e.uv.row(c) = p.transpose();
  }
  // Interior: uniform weights (1 per interior edge: 1/2 from each of its faces).
  homeo_detail::InteriorSolver(d).solve(homeo_detail::SideWeights(d.faces.size(), {0.5, 0.5, 0.5}), e.uv);
  homeo_detail::update_area_statistics(e, sides);
  return e;
}

void verify_embedding(const DiskEmbedding& e, const std::string& what) {
  double total = 0;
  for (const auto& f : e.disk.faces) total += signed_area(e.uv, f);
  if (e.non_positive > 0)
    throw NumericalError(fmt::format("{}: {} triangles of the disk embedding are flipped or degenerate (smallest "
                                     "area ratio {:.3g})",
                                     what, e.non_positive, e.min_area_ratio));
  // Positive triangles whose areas sum to the polygon's cover it exactly once.
  double polygon = 0;
  const std::size_t m = e.disk.boundary.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d p = e.uv.row(e.disk.boundary[i]), q = e.uv.row(e.disk.boundary[(i + 1) % m]);
    polygon += 0.5 * (p.x() * q.y() - p.y() * q.x());
  }
  if (std::abs(total - polygon) > 1e-9 * polygon)
    throw NumericalError(fmt::format("{}: the embedded triangles cover area {:.12g}, the boundary polygon {:.12g}",
                                     what, total, polygon));
}

}  // namespace homap
