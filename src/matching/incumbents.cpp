#include "matching/incumbents.h"

#include <cmath>

namespace homap::matching_detail {

bool same(const Snapshot& x, const Snapshot& y) {
  auto eq = [](const std::optional<Solution>& a, const std::optional<Solution>& b) {
    return a.has_value() == b.has_value() && (!a || a->M == b->M);
  };
  return eq(x.first, y.first) && eq(x.second, y.second);
}

bool Incumbents::insert(const MatrixXl& M, double objective) {
  std::lock_guard<std::mutex> lock(mutex_);
  if ((best_ && best_->M == M) || (second_ && second_->M == M)) return false;
  const bool better = !best_ || objective < best_->objective;
  if (better) {
    second_ = std::move(best_);
    best_ = Solution{M, objective};
  } else if (!second_ || objective < second_->objective) {
    second_ = Solution{M, objective};
  } else {
    return false;
  }
  best_objective_ = best_->objective;
  second_objective_ = second_ ? second_->objective : kInf;
  if (log_) accepted_.push_back(Solution{M, objective});
  return better;
}

bool Incumbents::has_best() const { return std::isfinite(best_objective()); }

MatrixXl Incumbents::best_matrix() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return best_->M;
}

Snapshot Incumbents::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {best_, second_};
}

}  // namespace homap::matching_detail
