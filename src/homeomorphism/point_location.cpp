#include "homeomorphism/point_location.h"

#include <algorithm>
#include <cmath>

namespace homap::homeo_detail {

TriangleLocator::TriangleLocator(const Eigen::MatrixX2d& uv, const std::vector<std::array<Index, 3>>& faces)
    : uv_(uv), faces_(faces) {
  low_ = uv.colwise().minCoeff().transpose();
  const Eigen::Vector2d high = uv.colwise().maxCoeff().transpose();
  const int n = int(std::ceil(std::sqrt(double(std::max<std::size_t>(faces.size(), 1)))));
  nx_ = ny_ = std::max(1, n);
  cell_ = ((high - low_) / double(n)).cwiseMax(1e-300);
  std::vector<Index> count(std::size_t(nx_) * ny_ + 1, 0);
  auto for_cells = [&](Index f, auto&& visit) {
    Eigen::Vector2d lo = uv.row(faces[f][0]), hi = lo;
    for (int k = 1; k < 3; ++k) lo = lo.cwiseMin(uv.row(faces[f][k]).transpose()), hi = hi.cwiseMax(uv.row(faces[f][k]).transpose());
    for (int y = cell_y(lo.y()); y <= cell_y(hi.y()); ++y)
      for (int x = cell_x(lo.x()); x <= cell_x(hi.x()); ++x) visit(std::size_t(y) * nx_ + x);
  };
  for (Index f = 0; f < Index(faces.size()); ++f) for_cells(f, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c + 1 < count.size(); ++c) count[c + 1] += count[c];
  offset_ = count;
  items_.resize(offset_.back());
  std::vector<Index> fill(offset_.begin(), offset_.end() - 1);
  for (Index f = 0; f < Index(faces.size()); ++f) for_cells(f, [&](std::size_t c) { items_[fill[c]++] = f; });
}

int TriangleLocator::cell_x(double x) const { return std::clamp(int((x - low_.x()) / cell_.x()), 0, nx_ - 1); }
int TriangleLocator::cell_y(double y) const { return std::clamp(int((y - low_.y()) / cell_.y()), 0, ny_ - 1); }

Location TriangleLocator::locate(const Eigen::Vector2d& p) const {
  Location best;
  best.worst = -std::numeric_limits<double>::infinity();
  const std::size_t c = std::size_t(cell_y(p.y())) * nx_ + cell_x(p.x());
  for (Index t = offset_[c]; t < offset_[c + 1]; ++t) {
    const auto& f = faces_[items_[t]];
    const Eigen::Vector2d a = uv_.row(f[0]), b = uv_.row(f[1]), q = uv_.row(f[2]);
    const double det = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    if (!(det > 0)) continue;
    const double w1 = ((p - a).x() * (q - a).y() - (p - a).y() * (q - a).x()) / det;
    const double w2 = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / det;
    const Eigen::Vector3d w(1 - w1 - w2, w1, w2);
    if (w.minCoeff() > best.worst) {
      best.face = items_[t];
      best.worst = w.minCoeff();
      best.weights = w;
    }
  }
  if (best.face >= 0) {
    best.worst = std::min(best.worst, 0.0);
    best.weights = best.weights.cwiseMax(0.0);
    best.weights /= best.weights.sum();
  }
  return best;
}

}  // namespace homap::homeo_detail
