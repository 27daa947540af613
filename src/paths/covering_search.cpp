#include "paths/covering_search.h"

#include <fmt/format.h>

#include <queue>
#include <unordered_map>

#include "homap/error.h"

namespace homap::detail {

SurfaceGraph::SurfaceGraph(const Surface& s) {
  const Index n = s.num_vertices();
  out_offset.assign(n + 1, 0);
  for (Index h = 0; h < s.num_halfedges(); ++h) ++out_offset[s.tail(h) + 1];
  for (Index v = 0; v < n; ++v) out_offset[v + 1] += out_offset[v];
  out_halfedge.resize(s.num_halfedges());
  std::vector<Index> fill(out_offset.begin(), out_offset.end() - 1);
  for (Index h = 0; h < s.num_halfedges(); ++h) out_halfedge[fill[s.tail(h)]++] = h;
  edge_length.resize(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) edge_length[e] = s.edge_length(e);
}

std::vector<double> surface_distances(const Surface& s, const SurfaceGraph& graph, Index source) {
  std::vector<double> dist(s.num_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[source] = 0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (Index t = graph.out_offset[v]; t < graph.out_offset[v + 1]; ++t) {
      const Index h = graph.out_halfedge[t];
      const Index w = s.head(h);
      const double dw = d + graph.edge_length[s.edge(h)];
      if (dw < dist[w]) {
        dist[w] = dw;
        queue.emplace(dw, w);
      }
    }
  }
  return dist;
}

namespace {

/// Period vectors are interned: states refer to them by id, and transitions across support edges are cached.
class PeriodTable {
 public:
  explicit PeriodTable(int n) : n_(n) {}
  int intern(const std::vector<int>& p) {
    auto [it, inserted] = ids_.try_emplace(p, int(ids_.size()));
    if (inserted) pool_.insert(pool_.end(), p.begin(), p.end());
    return it->second;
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

 private:
  struct Hash {
    std::size_t operator()(const std::vector<int>& p) const {
      std::size_t h = 1469598103934665603ull;
      for (int x : p) h = (h ^ std::size_t(std::uint32_t(x))) * 1099511628211ull;
      return h;
    }
  };
  int n_;
  std::vector<int> pool_;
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
  std::size_t slot(std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 17) & mask_; }
  void rehash(std::size_t capacity) {
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    std::vector<std::int32_t> old_values = std::move(values_);
    keys_.assign(capacity, kEmpty);
    values_.assign(capacity, -1);
    mask_ = capacity - 1;
    size_ = 0;
    for (std::size_t i = 0; i < old_keys.size(); ++i)
      if (old_keys[i] != kEmpty) insert(old_keys[i], old_values[i]);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace

std::optional<CoverSearchResult> cover_search(const Surface& s, const SurfaceGraph& graph,
                                              const PeriodCochains& cochains, Index from, Index to,
                                              const Eigen::VectorXi& target_periods,
                                              const std::vector<double>& lower_bound_to_goal,
                                              const std::vector<char>& excluded, double length_bound,
                                              std::size_t max_states, const std::string& what) {
  const int n = int(target_periods.size());
  const std::uint64_t nv = std::uint64_t(s.num_vertices());
  PeriodTable periods(n);
  const int zero = periods.intern(std::vector<int>(n, 0));
  const int target = periods.intern(std::vector<int>(target_periods.data(), target_periods.data() + n));
  const std::uint64_t goal_key = std::uint64_t(target) * nv + std::uint64_t(to);

  // State arrays, indexed densely in creation order.
  std::vector<Index> vertex, via;  // via: halfedge that reached the state
  std::vector<std::int32_t> parent, period;
  std::vector<double> dist;
  std::vector<char> settled;
  StateTable table;
  auto create = [&](Index v, int p, double d, std::int32_t par, Index h, std::uint64_t key) {
    if (vertex.size() >= max_states)
      throw NumericalError(fmt::format(
          "{}: the homology-cover search exceeded its budget of {} states before reaching the requested class "
          "(surface '{}', {} vertices); raise LoopSearchOptions::max_states or ask for a class with shorter "
          "representatives",
          what, max_states, s.source(), s.num_vertices()));
    const auto id = std::int32_t(vertex.size());
    vertex.push_back(v);
    period.push_back(p);
    dist.push_back(d);
    parent.push_back(par);
    via.push_back(h);
    settled.push_back(0);
    table.insert(key, id);
    return id;
  };

  using Item = std::pair<double, std::int32_t>;  // (dist + lower bound, state)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const std::uint64_t start_key = std::uint64_t(zero) * nv + std::uint64_t(from);
  queue.emplace(lower_bound_to_goal[from], create(from, zero, 0.0, -1, -1, start_key));
  while (!queue.empty()) {
    const auto [f, id] = queue.top();
    queue.pop();
    if (settled[id]) continue;
    if (f >= length_bound) return std::nullopt;
    settled[id] = 1;
    const Index v = vertex[id];
    const int p = period[id];
    const double d = dist[id];
    if (std::uint64_t(p) * nv + std::uint64_t(v) == goal_key) {
      CoverSearchResult result;
      result.length = d;
      result.states = vertex.size();
      for (std::int32_t t = id; parent[t] >= 0; t = parent[t]) result.path.push_back(via[t]);
      std::reverse(result.path.begin(), result.path.end());
      return result;
    }
    for (Index t = graph.out_offset[v]; t < graph.out_offset[v + 1]; ++t) {
      const Index h = graph.out_halfedge[t];
      const Index w = s.head(h);
      if (excluded[w] && w != to) continue;
      const Index e = s.edge(h);
      const int q = cochains.offset[e] == cochains.offset[e + 1] ? p : periods.step(p, e, s.sign(h), cochains);
      const double dw = d + graph.edge_length[e];
      const double fw = dw + lower_bound_to_goal[w];
      if (fw >= length_bound) continue;
      const std::uint64_t key = std::uint64_t(q) * nv + std::uint64_t(w);
      std::int32_t u = table.find(key);
      if (u < 0) {
        u = create(w, q, dw, id, h, key);
      } else if (settled[u] || dw >= dist[u]) {
        continue;
      } else {
        dist[u] = dw;
        parent[u] = id;
        via[u] = h;
      }
      queue.emplace(fw, u);
    }
  }
  return std::nullopt;
}

}  // namespace homap::detail
