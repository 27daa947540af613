// Smoothing of a disk embedding (docs/homeomorphism.md "Smoothing"): every iterate is a Tutte solve with positive
// weights, hence a bijection onto the polygon (Floater 2003); the weights start as mean-value weights (Floater
// 2003) and are then divided by the vertices' L2 stretch (Yoshizawa, Belyaev, Seidel 2004), which spreads out
// the regions the embedding compresses.
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "homap/error.h"
#include "homap/homeomorphism.h"
#include "homeomorphism/embedding_detail.h"

namespace homap {
namespace homeo_detail {

InteriorSolver::InteriorSolver(const CutDisk& disk) : disk_(disk), unknown_(disk.vertex.size(), 0) {
  for (Index c : disk.boundary) unknown_[c] = -1;
  for (Index& u : unknown_)
    if (u >= 0) u = interior_++;
}

void InteriorSolver::solve(const SideWeights& weights, Eigen::MatrixX2d& uv) {
  if (interior_ == 0) return;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(disk_.faces.size() * 12);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(interior_, 2);
  for (std::size_t f = 0; f < disk_.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const double w = weights[f][k];
      if (!(w > 0) || !std::isfinite(w))
        throw NumericalError(fmt::format("disk embedding: weight {:.3g} of side {} of face {} is not positive", w, k, f));
      const Index i = disk_.faces[f][k], j = disk_.faces[f][(k + 1) % 3];
      for (auto [x, y] : {std::pair{i, j}, std::pair{j, i}}) {
        if (unknown_[x] < 0) continue;
        triplets.emplace_back(unknown_[x], unknown_[x], w);
        // The same pattern every call (an explicit zero where y is fixed), so the symbolic analysis is reused.
        if (unknown_[y] >= 0) triplets.emplace_back(unknown_[x], unknown_[y], -w);
        else rhs.row(unknown_[x]) += w * uv.row(y);
      }
    }
  SparseMatrix L(interior_, interior_);
  L.setFromTriplets(triplets.begin(), triplets.end());
  if (solver_) solver_->refactorize(L);
  else solver_ = std::make_unique<PositiveDefiniteSolver>(L);
  const Eigen::MatrixXd x = solver_->solve(rhs);
  for (Index c = 0; c < Index(unknown_.size()); ++c)
    if (unknown_[c] >= 0) uv.row(c) = x.row(unknown_[c]);
}

}  // namespace homeo_detail

namespace {

/// Symmetrized mean-value weights per face side: side (i, j) of face f gets (tan(α_i/2) + tan(α_j/2)) / (2 |ij|)
/// with α the face's angles, so an interior edge's weight is (w_ij + w_ji) / 2 of Floater's weights (positive).
homeo_detail::SideWeights mean_value_side_weights(const Surface& s, const CutDisk& d) {
  homeo_detail::SideWeights w(d.faces.size());
  for (std::size_t f = 0; f < d.faces.size(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = s.position(d.vertex[d.faces[f][k]]);
    double half_tan[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      // tan(α/2) = |u × v| / (|u||v| + u·v).
      half_tan[k] = u.cross(v).norm() / (u.norm() * v.norm() + u.dot(v));
    }
    for (int k = 0; k < 3; ++k)
      w[f][k] = (half_tan[k] + half_tan[(k + 1) % 3]) / (2 * (p[(k + 1) % 3] - p[k]).norm());
  }
  return w;
}

/// Squared L2 stretch (Sander et al. 2001) of the map uv -> surface on every face, with uv scaled to the
/// surface's total area (so an isometry has stretch 1 and every map at least 1 overall).
Eigen::VectorXd squared_face_stretch(const Surface& s, const DiskEmbedding& e, double uv_area) {
  const CutDisk& d = e.disk;
  double surface_area = 0;
  for (std::size_t f = 0; f < d.faces.size(); ++f) surface_area += s.face_area(Index(f));
  const double scale2 = uv_area / surface_area;  // 1 / (uv scale factor)^2
  Eigen::VectorXd out(d.faces.size());
  for (std::size_t f = 0; f < d.faces.size(); ++f) {
    const auto& c = d.faces[f];
    Eigen::Vector3d q[3];
    Eigen::Vector2d t[3];
    for (int k = 0; k < 3; ++k) q[k] = s.position(d.vertex[c[k]]), t[k] = e.uv.row(c[k]).transpose();
    const double area2 = 2 * homeo_detail::signed_area(e.uv, c);
    const Eigen::Vector3d ss = (q[0] * (t[1].y() - t[2].y()) + q[1] * (t[2].y() - t[0].y()) +
                                q[2] * (t[0].y() - t[1].y())) / area2;
    const Eigen::Vector3d st = (q[0] * (t[2].x() - t[1].x()) + q[1] * (t[0].x() - t[2].x()) +
                                q[2] * (t[1].x() - t[0].x())) / area2;
    out[Index(f)] = 0.5 * (ss.squaredNorm() + st.squaredNorm()) * scale2;
  }
  return out;
}

double total_stretch(const Surface& s, const CutDisk& d, const Eigen::VectorXd& face_stretch2) {
  double sum = 0, area = 0;
  for (std::size_t f = 0; f < d.faces.size(); ++f) {
    sum += s.face_area(Index(f)) * face_stretch2[Index(f)];
    area += s.face_area(Index(f));
  }
  return std::sqrt(sum / area);
}

}  // namespace

double embedding_stretch(const Surface& s, const DiskEmbedding& e) {
  double uv_area = 0;
  for (const auto& f : e.disk.faces) uv_area += homeo_detail::signed_area(e.uv, f);
  if (e.non_positive > 0 || !(uv_area > 0)) return std::numeric_limits<double>::infinity();
  return total_stretch(s, e.disk, squared_face_stretch(s, e, uv_area));
}

SmoothingStats smooth_embedding(const LoopSystem& system, DiskEmbedding& e, int iterations) {
  if (iterations < 0) throw InputError(fmt::format("smoothing: {} iterations (must be >= 0)", iterations));
  const Surface& s = system.mesh.surface;
  const int sides = int(system.boundary_word.size());
  SmoothingStats stats;
  stats.stretch_before = embedding_stretch(s, e);
  stats.stretch_after = stats.stretch_before;
  if (iterations == 0) return stats;
  const double uv_area = homeo_detail::polygon_area(sides);
  homeo_detail::InteriorSolver solver(e.disk);
  homeo_detail::SideWeights weights = mean_value_side_weights(s, e.disk);
  DiskEmbedding trial = e;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < iterations; ++it) {
    if (it > 0) {
      // Yoshizawa et al.'s update w_ij /= σ_j, symmetrized as w_ij /= σ_i σ_j (the factor σ_i is common to
      // vertex i's row, so the averages are the same).
      const Eigen::VectorXd face2 = squared_face_stretch(s, trial, uv_area);
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(Index(trial.uv.rows())), area = sum;
      for (std::size_t f = 0; f < trial.disk.faces.size(); ++f)
        for (Index c : trial.disk.faces[f]) {
          sum[c] += s.face_area(Index(f)) * face2[Index(f)];
          area[c] += s.face_area(Index(f));
        }
      const Eigen::VectorXd sigma = (sum.array() / area.array()).sqrt();
      for (std::size_t f = 0; f < trial.disk.faces.size(); ++f)
        for (int k = 0; k < 3; ++k)
          weights[f][k] /= sigma[trial.disk.faces[f][k]] * sigma[trial.disk.faces[f][(k + 1) % 3]];
      // Keep the weights' range within what the factorization resolves.
      double top = 0;
      for (const auto& w : weights) top = std::max({top, w[0], w[1], w[2]});
      for (auto& w : weights)
        for (double& x : w) x = std::max(x / top, 1e-12);
    }
    solver.solve(weights, trial.uv);
    homeo_detail::update_area_statistics(trial, sides);
    if (trial.non_positive > 0) break;  // rounding defeated the guarantee: keep the last valid iterate
    const double stretch = total_stretch(s, trial.disk, squared_face_stretch(s, trial, uv_area));
    if (!(stretch < previous)) break;  // the reweighting no longer helps
    previous = stretch;
    ++stats.iterations;
    if (!(stretch < stats.stretch_after)) continue;
    e.uv = trial.uv;
    e.min_area_ratio = trial.min_area_ratio;
    e.non_positive = 0;
    stats.stretch_after = stretch;
  }
  return stats;
}

}  // namespace homap
