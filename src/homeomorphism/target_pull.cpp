// Pulling B's disk embedding toward an input map (docs/homeomorphism.md "Smoothing"): the composite map sends
// vertex v of A to the point of B's embedding at uv_A(v), so it equals the input map at v when the input image
// of v sits at uv_A(v) in B's embedding. A regularized least-squares fit gives B's positions, and a line search
// toward them stops before any triangle flips, so every accepted step keeps the embedding a bijection.
#include <fmt/format.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

#include "homap/error.h"
#include "homap/homeomorphism.h"
#include "homeomorphism/embedding_detail.h"

namespace homap {
namespace {

constexpr double kPullLocateTolerance = 1e-9;  // barycentric slack when finding the refined face of a target
constexpr double kPullStepShare = 0.9;         // of the largest flip-free step
// Weight of the uniform Dirichlet term per interior vertex relative to one target: too small, and the fit flips
// triangles at once so the line search hardly moves; too large, and each round moves only a little.
constexpr double kPullRegularization = 10;

/// The corner of the regular `sides`-gon e^{2πij/sides}.
Eigen::Vector2d pull_corner(int j, int sides) {
  const double angle = 2 * M_PI * double(((j % sides) + sides) % sides) / sides;
  return {std::cos(angle), std::sin(angle)};
}

/// The side pairings as rigid motions: pairing[j] maps the polygon onto its copy across side j (the partner
/// side j', which runs the same loop the other way, onto side j reversed).
std::vector<std::pair<Eigen::Matrix2d, Eigen::Vector2d>> side_pairings(const std::vector<int>& word) {
  const int sides = int(word.size());
  std::vector<std::pair<Eigen::Matrix2d, Eigen::Vector2d>> out;
  for (int j = 0; j < sides; ++j) {
    const int partner = int(std::find(word.begin(), word.end(), -word[j]) - word.begin());
    if (partner == sides) throw NumericalError("target pull: a side of the boundary word has no partner");
    const Eigen::Vector2d p = pull_corner(partner, sides), q = pull_corner(partner + 1, sides);
    const Eigen::Vector2d to_p = pull_corner(j + 1, sides), to_q = pull_corner(j, sides);
    const double angle = std::atan2((to_q - to_p).y(), (to_q - to_p).x()) - std::atan2((q - p).y(), (q - p).x());
    Eigen::Matrix2d r;
    r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    out.emplace_back(r, to_p - r * p);
  }
  return out;
}

/// The refined face of `mesh` containing a point of its original surface and the point's weights there.
struct RefinedLocator {
  explicit RefinedLocator(const RefinedSurface& mesh) : mesh_(mesh) {
    Index n = 0;
    for (Index f : mesh.original_face) n = std::max(n, f + 1);
    offset_.assign(std::size_t(n) + 1, 0);
    for (Index f : mesh.original_face) ++offset_[std::size_t(f) + 1];
    for (std::size_t i = 0; i + 1 < offset_.size(); ++i) offset_[i + 1] += offset_[i];
    faces_.resize(mesh.original_face.size());
    std::vector<Index> fill(offset_.begin(), offset_.end() - 1);
    for (Index f = 0; f < Index(mesh.original_face.size()); ++f) faces_[fill[mesh.original_face[f]]++] = f;
  }
  std::pair<Index, Eigen::Vector3d> locate(const SurfacePoint& p) const {
    std::pair<Index, Eigen::Vector3d> best{-1, Eigen::Vector3d::Zero()};
    if (p.face < 0 || std::size_t(p.face) + 1 >= offset_.size()) return best;
    const Eigen::Vector3d target(1 - p.u - p.v, p.u, p.v);
    double worst = -std::numeric_limits<double>::infinity();
    for (Index t = offset_[p.face]; t < offset_[p.face + 1]; ++t) {
      // Rows of corner_coordinates: the corners in the original face's coordinates; solve Cᵀ w = target.
      const Eigen::Vector3d w = mesh_.corner_coordinates[faces_[t]].transpose().partialPivLu().solve(target);
      if (w.minCoeff() > worst) worst = w.minCoeff(), best = {faces_[t], w};
    }
    if (worst < -kPullLocateTolerance) best.first = -1;
    return best;
  }

 private:
  const RefinedSurface& mesh_;
  std::vector<Index> offset_, faces_;
};

/// Largest t in (0, 1] such that every triangle of x0 + t (x1 - x0) stays positive (1 if none flips).
double flip_free_step(const std::vector<std::array<Index, 3>>& faces, const Eigen::MatrixX2d& x0,
                      const Eigen::MatrixX2d& x1) {
  double t_max = 1;
  for (const auto& f : faces) {
    const Eigen::Vector2d a = x0.row(f[0]), b = x0.row(f[1]), c = x0.row(f[2]);
    const Eigen::Vector2d da = x1.row(f[0]).transpose() - a, db = x1.row(f[1]).transpose() - b,
                          dc = x1.row(f[2]).transpose() - c;
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    // 2 area(t) = cross(e1 + t d1, e2 + t d2) = k0 + k1 t + k2 t².
    const Eigen::Vector2d e1 = b - a, e2 = c - a, d1 = db - da, d2 = dc - da;
    const double k0 = cross(e1, e2), k1 = cross(e1, d2) + cross(d1, e2), k2 = cross(d1, d2);
    double root = std::numeric_limits<double>::infinity();
    if (std::abs(k2) < 1e-300) {
      if (k1 < 0) root = -k0 / k1;
    } else {
      const double disc = k1 * k1 - 4 * k2 * k0;
      if (disc >= 0) {
        const double s = std::sqrt(disc);
        for (double r : {(-k1 - s) / (2 * k2), (-k1 + s) / (2 * k2)})
          if (r > 0) root = std::min(root, r);
      }
    }
    t_max = std::min(t_max, root);
  }
  return t_max;
}

}  // namespace

PullStats pull_toward_targets(const LoopSystem& a, const DiskEmbedding& ea, const LoopSystem& b, DiskEmbedding& eb,
                              const std::vector<SurfacePoint>& targets, int rounds) {
  if (rounds < 0) throw InputError(fmt::format("target pull: {} rounds (must be >= 0)", rounds));
  if (Index(targets.size()) != a.mesh.original_vertices)
    throw InputError(fmt::format("target pull: {} targets for {} vertices of A", targets.size(),
                                 a.mesh.original_vertices));
  const int sides = int(b.boundary_word.size());
  const CutDisk& db = eb.disk;
  // Copies of every original vertex of A in A's disk, and the side pairings' images of their positions.
  std::vector<std::vector<Index>> copies(std::size_t(a.mesh.original_vertices));
  for (Index c = 0; c < Index(ea.disk.vertex.size()); ++c)
    if (ea.disk.vertex[c] < a.mesh.original_vertices) copies[ea.disk.vertex[c]].push_back(c);
  const auto pairings = side_pairings(b.boundary_word);
  struct Target {
    Index face;
    Eigen::Vector3d w;
    Index v;
  };
  std::vector<Target> located;
  const RefinedLocator locator(b.mesh);
  for (Index v = 0; v < Index(targets.size()); ++v) {
    if (targets[v].face < 0) continue;
    const auto [f, w] = locator.locate(targets[v]);
    if (f < 0) throw InputError(fmt::format("target pull: the target of vertex {} of A is not on B", v));
    located.push_back({f, w, v});
  }
  std::vector<Index> unknown(db.vertex.size(), 0);
  for (Index c : db.boundary) unknown[c] = -1;
  Index n = 0;
  for (Index& u : unknown)
    if (u >= 0) u = n++;
  PullStats stats;
  if (located.empty() || n == 0 || rounds == 0) return stats;
  const double mu = kPullRegularization * double(located.size()) / double(n);
  auto current = [&](const Target& t) -> Eigen::Vector2d {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) p += t.w[k] * eb.uv.row(db.faces[t.face][k]).transpose();
    return p;
  };
  // Near either cut the input image of v can lie across a side of B's polygon from uv_A(v): take the copy of
  // the target nearest to where the image point is now.
  auto chosen = [&](const Target& t) -> Eigen::Vector2d {
    const Eigen::Vector2d here = current(t);
    Eigen::Vector2d best = here;
    double best_distance = std::numeric_limits<double>::infinity();
    for (Index c : copies[t.v]) {
      const Eigen::Vector2d x = ea.uv.row(c).transpose();
      auto consider = [&](const Eigen::Vector2d& y) {
        if ((y - here).norm() < best_distance) best_distance = (y - here).norm(), best = y;
      };
      consider(x);
      for (const auto& [r, s] : pairings) consider(r * x + s);
    }
    return best;
  };
  auto residual = [&] {
    double sum = 0;
    for (const Target& t : located) sum += (current(t) - chosen(t)).squaredNorm();
    return std::sqrt(sum / double(located.size()));
  };
  stats.residual_before = stats.residual_after = residual();
  for (int round = 0; round < rounds; ++round) {
    // min Σ_t |P_t x − target_t|² + mu Σ_edges |x_i − x_j|², boundary fixed.
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    for (const Target& t : located) {
      const Eigen::Vector2d goal = chosen(t);
      const auto& f = db.faces[t.face];
      Eigen::Vector2d fixed_part = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k)
        if (unknown[f[k]] < 0) fixed_part += t.w[k] * eb.uv.row(f[k]).transpose();
      for (int i = 0; i < 3; ++i) {
        if (unknown[f[i]] < 0) continue;
        rhs.row(unknown[f[i]]) += t.w[i] * (goal - fixed_part).transpose();
        for (int j = 0; j < 3; ++j)
          if (unknown[f[j]] >= 0) triplets.emplace_back(unknown[f[i]], unknown[f[j]], t.w[i] * t.w[j]);
      }
    }
    for (const auto& f : db.faces)
      for (int k = 0; k < 3; ++k) {
        const Index i = f[k], j = f[(k + 1) % 3];
        for (auto [x, y] : {std::pair{i, j}, std::pair{j, i}}) {
          if (unknown[x] < 0) continue;
          triplets.emplace_back(unknown[x], unknown[x], 0.5 * mu);
          if (unknown[y] >= 0) triplets.emplace_back(unknown[x], unknown[y], -0.5 * mu);
          else rhs.row(unknown[x]) += 0.5 * mu * eb.uv.row(y);
        }
      }
    SparseMatrix system(n, n);
    system.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::MatrixXd x = PositiveDefiniteSolver(system).solve(rhs);
    Eigen::MatrixX2d goal = eb.uv;
    for (Index c = 0; c < Index(unknown.size()); ++c)
      if (unknown[c] >= 0) goal.row(c) = x.row(unknown[c]);
    const double t_max = flip_free_step(db.faces, eb.uv, goal);
    const double step = t_max >= 1 ? 1.0 : kPullStepShare * t_max;
    DiskEmbedding trial = eb;
    trial.uv = eb.uv + step * (goal - eb.uv);
    homeo_detail::update_area_statistics(trial, sides);
    if (trial.non_positive > 0) break;  // rounding at the flip limit: keep the last valid embedding
    std::swap(eb.uv, trial.uv);
    const double r = residual();
    if (!(r < stats.residual_after)) {  // the copies chosen changed for the worse: undo
      std::swap(eb.uv, trial.uv);
      break;
    }
    eb.min_area_ratio = trial.min_area_ratio;
    stats.residual_after = r;
    stats.steps.push_back(step);
    if (step == 1.0 && round > 0) break;  // reached the fit
  }
  return stats;
}

MapDistance map_distance(const Surface& b, const std::vector<SurfacePoint>& x, const std::vector<SurfacePoint>& y) {
  if (x.size() != y.size())
    throw InputError(fmt::format("map distance: {} and {} images (one per vertex of A each)", x.size(), y.size()));
  MapDistance d;
  for (std::size_t v = 0; v < x.size(); ++v) {
    if (x[v].face < 0 || y[v].face < 0) continue;
    const double e = (point_position(b, x[v]) - point_position(b, y[v])).norm();
    d.mean += e, d.max = std::max(d.max, e), ++d.compared;
  }
  const double diag = b.bounding_box_diagonal();
  if (d.compared > 0) d.mean /= double(d.compared) * diag;
  d.max /= diag;
  return d;
}

}  // namespace homap
