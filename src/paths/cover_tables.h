#pragma once
// Flat tables of homology-cover searches (paths' cover searches, cut_graph's arc search): interned period
// vectors with cached transitions, and an open-addressing map from state keys to dense state indices.
#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "homap/paths.h"

namespace homap::detail {

/// Period vectors are interned: states refer to them by id, and transitions across support edges are cached.
class PeriodTable {
 public:
  PeriodTable(int n, const Eigen::VectorXi& target) : n_(n), target_(target) {}
  int intern(const std::vector<int>& p) {
    auto [it, inserted] = ids_.try_emplace(p, int(ids_.size()));
    if (inserted) {
      pool_.insert(pool_.end(), p.begin(), p.end());
      std::vector<int> wrong;
      for (int k = 0; k < n_; ++k)
        if (p[k] != target_[k]) wrong.push_back(k);
      mismatch_offset_.push_back(Index(mismatched_.size()));
      mismatched_.insert(mismatched_.end(), wrong.begin(), wrong.end());
      mismatch_end_.push_back(Index(mismatched_.size()));
    }
    return it->second;
  }
  /// The period indices k where periods(id) differs from the target.
  std::pair<const int*, const int*> mismatched(int id) const {
    return {mismatched_.data() + mismatch_offset_[id], mismatched_.data() + mismatch_end_[id]};
  }
  /// The id of periods(id) + sign * η(e).
  int step(int id, Index e, int sign, const PeriodCochains& c) {
    const std::uint64_t key = (std::uint64_t(id) << 33) | (std::uint64_t(e) << 1) | (sign > 0 ? 1u : 0u);
    if (auto it = transitions_.find(key); it != transitions_.end()) return it->second;
    std::vector<int> p(pool_.begin() + std::ptrdiff_t(id) * n_, pool_.begin() + std::ptrdiff_t(id + 1) * n_);
    for (Index t = c.offset[e]; t < c.offset[e + 1]; ++t) p[c.index[t]] += sign * c.value[t];
    const int next = intern(p);
    transitions_.emplace(key, next);
    return next;
  }
  /// The id of periods(id) + sign * row, where row (n values) is η on edge e: the same cache as step.
  int step_dense(int id, Index e, int sign, const int* row) {
    const std::uint64_t key = (std::uint64_t(id) << 33) | (std::uint64_t(e) << 1) | (sign > 0 ? 1u : 0u);
    if (auto it = transitions_.find(key); it != transitions_.end()) return it->second;
    std::vector<int> p(pool_.begin() + std::ptrdiff_t(id) * n_, pool_.begin() + std::ptrdiff_t(id + 1) * n_);
    for (int k = 0; k < n_; ++k) p[k] += sign * row[k];
    const int next = intern(p);
    transitions_.emplace(key, next);
    return next;
  }
  /// The id of periods(id) + direction * target (direction = ±1): the deck transformation by the goal's periods.
  int shifted(int id, int direction) {
    auto& cache = shift_cache_[direction > 0 ? 1 : 0];
    if (std::size_t(id) < cache.size() && cache[id] >= 0) return cache[id];
    std::vector<int> p(pool_.begin() + std::ptrdiff_t(id) * n_, pool_.begin() + std::ptrdiff_t(id + 1) * n_);
    for (int k = 0; k < n_; ++k) p[k] += direction * target_[k];
    const int result = intern(p);
    if (cache.size() <= std::size_t(id)) cache.resize(std::size_t(id) + 1, -1);
    cache[id] = result;
    return result;
  }

 private:
  std::vector<int> shift_cache_[2];
  struct Hash {
    std::size_t operator()(const std::vector<int>& p) const {
      std::size_t h = 1469598103934665603ull;
      for (int x : p) h = (h ^ std::size_t(std::uint32_t(x))) * 1099511628211ull;
      return h;
    }
  };
  int n_;
  Eigen::VectorXi target_;
  std::vector<int> pool_, mismatched_;
  std::vector<Index> mismatch_offset_, mismatch_end_;
  std::unordered_map<std::vector<int>, int, Hash> ids_;
  std::unordered_map<std::uint64_t, int> transitions_;
};

/// Open-addressing map from a state key (period id, vertex) to a dense state index.
class StateTable {
 public:
  StateTable() { rehash(1 << 16); }
  /// Index of `key`, or -1; `insert` adds it with the given value.
  std::int32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == kEmpty) return -1;
      if (keys_[i] == key) return values_[i];
    }
  }
  void insert(std::uint64_t key, std::int32_t value) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = slot(key);
    while (keys_[i] != kEmpty) i = (i + 1) & mask_;
    keys_[i] = key;
    values_[i] = value;
    ++size_;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  // Fibonacci hashing: the top bits of the product depend on all bits of the key.
  std::size_t slot(std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    std::vector<std::int32_t> old_values = std::move(values_);
    keys_.assign(capacity, kEmpty);
    values_.assign(capacity, -1);
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    size_ = 0;
    for (std::size_t i = 0; i < old_keys.size(); ++i)
      if (old_keys[i] != kEmpty) insert(old_keys[i], old_values[i]);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace homap::detail
