#pragma once
// The best and second-best feasible matrices found so far. Read by every search thread (the thresholds, without
// the lock); a worker keeps its own, logged, and its log is merged in order at commits (subtrees.cpp).
#include <atomic>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "matching/lattice.h"
#include "matching/problem.h"

namespace homap::matching_detail {

struct Solution {
  MatrixXl M;
  double objective;
};

using Snapshot = std::pair<std::optional<Solution>, std::optional<Solution>>;  // best, second

/// The same matrices (objectives follow from them).
bool same(const Snapshot& x, const Snapshot& y);

class Incumbents {
 public:
  /// Keeps M if it is new and better than the best or the second; true if it became the best.
  bool insert(const MatrixXl& M, double objective);

  double best_objective() const { return best_objective_.load(std::memory_order_relaxed); }  // +inf if none
  double second_objective() const { return second_objective_.load(std::memory_order_relaxed); }
  bool has_best() const;
  MatrixXl best_matrix() const;
  Snapshot snapshot() const;

  /// From now on, keeps every insert that changed the best or the second, in order (a worker's finds).
  void start_log() { log_ = true; }
  /// The log so far (moved out).
  std::vector<Solution> take_log() { return std::move(accepted_); }
  /// Only once no other thread uses these incumbents.
  const std::optional<Solution>& best() const { return best_; }
  const std::optional<Solution>& second() const { return second_; }

 private:
  mutable std::mutex mutex_;
  std::optional<Solution> best_, second_;
  std::atomic<double> best_objective_{kInf}, second_objective_{kInf};
  bool log_ = false;
  std::vector<Solution> accepted_;
};

}  // namespace homap::matching_detail
