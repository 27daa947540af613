#include "cut_graph/arc_search.h"

#include <fmt/format.h>

#include <limits>
#include <queue>
#include <unordered_map>

#include "homap/error.h"
#include "paths/covering_search.h"

namespace homap::cut_detail {
namespace {

struct VectorHash {
  std::size_t operator()(const std::vector<int>& p) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : p) h = (h ^ std::size_t(std::uint32_t(x))) * 1099511628211ull;
    return h;
  }
};

/// Period vectors interned to dense ids.
class Periods {
 public:
  explicit Periods(int n) : n_(n) {}
  int intern(const std::vector<int>& p) {
    auto [it, inserted] = ids_.try_emplace(p, int(ids_.size()));
    if (inserted) pool_.insert(pool_.end(), p.begin(), p.end());
    return it->second;
  }
  int step(int id, const int* delta) {
    std::vector<int> p(pool_.begin() + std::ptrdiff_t(id) * n_, pool_.begin() + std::ptrdiff_t(id + 1) * n_);
    for (int k = 0; k < n_; ++k) p[k] += delta[k];
    return intern(p);
  }
  Eigen::VectorXd vector(int id) const {
    Eigen::VectorXd v(n_);
    for (int k = 0; k < n_; ++k) v[k] = pool_[std::size_t(id) * n_ + k];
    return v;
  }

 private:
  int n_;
  std::vector<int> pool_;
  std::unordered_map<std::vector<int>, int, VectorHash> ids_;
};

/// Tests vectors for linear independence of a fixed set (Gram–Schmidt on small integer vectors: exact enough,
/// the entries are tiny integers).
class IndependenceTest {
 public:
  explicit IndependenceTest(const std::vector<Eigen::VectorXi>& vectors) {
    for (const auto& v : vectors) {
      const Eigen::VectorXd r = residual(v.cast<double>());
      if (r.norm() > 1e-6) basis_.push_back(r.normalized());
    }
  }
  bool independent(const Eigen::VectorXd& v) const { return residual(v).norm() > 1e-6; }

 private:
  Eigen::VectorXd residual(Eigen::VectorXd v) const {
    for (const auto& b : basis_) v -= b.dot(v) * b;
    return v;
  }
  std::vector<Eigen::VectorXd> basis_;
};

}  // namespace

std::optional<ArcResult> shortest_arc(const PeriodMesh& m, const ArcQuery& q) {
  const Surface& s = m.surface();
  const int n = int(m.eta.cols());
  const std::vector<double> to_root = detail::surface_distances(s, detail::SurfaceGraph(s), q.root);
  const bool labelled = !q.out_labels.empty();
  std::vector<int> may_return(s.num_vertices(), 0);  // 1 + the spoke's label (0: may not return)
  for (std::size_t i = 0; i < q.in_spokes.size(); ++i) may_return[q.in_spokes[i]] = 1 + (labelled ? q.in_labels[i] : 0);
  std::vector<char> edge_active(s.num_edges(), 0);
  std::vector<double> length(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) edge_active[e] = !m.eta.row(e).isZero(), length[e] = s.edge_length(e);

  Periods periods(n);
  const int zero = periods.intern(std::vector<int>(n, 0));
  const int target =
      q.free_class ? -1 : periods.intern(std::vector<int>(q.target.data(), q.target.data() + q.target.size()));
  const IndependenceTest independence(q.independent_of);
  std::unordered_map<int, bool> accepted;  // per closed period id, for free_class
  auto accept = [&](int closed) {
    if (!q.free_class) return closed == target;
    auto [it, inserted] = accepted.try_emplace(closed, false);
    if (inserted) it->second = independence.independent(periods.vector(closed));
    return it->second;
  };

  std::vector<Index> vertex;
  std::vector<int> period;
  std::vector<double> dist;
  std::vector<std::int32_t> parent;
  std::vector<char> settled;
  std::vector<int> label;
  std::unordered_map<std::uint64_t, std::int32_t> index;
  index.reserve(std::size_t(s.num_vertices()) * 2);
  auto key = [&](Index v, int p) { return std::uint64_t(p) * std::uint64_t(s.num_vertices()) + std::uint64_t(v); };
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  auto reach = [&](Index w, int p, double d, std::int32_t from, int l) {
    std::uint64_t k = key(w, p);
    auto it = index.find(k);
    if (it != index.end() && label[it->second] != l) {  // a second label for this state (labelled searches)
      k |= std::uint64_t(1) << 63;
      it = index.find(k);
      if (it == index.end() && !labelled) return;
    }
    if (it == index.end()) {
      if (vertex.size() >= q.max_states)
        throw NumericalError(fmt::format(
            "{}: the homology-cover search exceeded its budget of {} states (surface '{}', {} vertices)", q.what,
            q.max_states, s.source(), s.num_vertices()));
      it = index.emplace(k, std::int32_t(vertex.size())).first;
      vertex.push_back(w), period.push_back(p), dist.push_back(d), parent.push_back(from), settled.push_back(0);
      label.push_back(l);
    } else {
      const std::int32_t u = it->second;
      if (label[u] != l || settled[u] || d >= dist[u]) return;  // a third label is dropped
      dist[u] = d, parent[u] = from;
    }
    queue.emplace(d + to_root[w], it->second);
  };
  auto periods_after = [&](int p, Index h) {
    if (!edge_active[s.edge(h)]) return p;
    const Eigen::VectorXi delta = m.along(h);
    return periods.step(p, delta.data());
  };

  for (std::size_t i = 0; i < q.out_spokes.size(); ++i) {
    const Index w = q.out_spokes[i];
    const Index h = s.find_halfedge(q.root, w);
    if (h < 0 || q.blocked[w]) continue;
    reach(w, periods_after(zero, h), s.edge_length(s.edge(h)), -1, labelled ? q.out_labels[i] : 0);
  }
  double best = std::numeric_limits<double>::infinity();
  std::int32_t best_state = -1;
  while (!queue.empty()) {
    const auto [f, id] = queue.top();
    queue.pop();
    if (f >= best) break;
    if (settled[id]) continue;
    settled[id] = 1;
    const Index v = vertex[id];
    const int p = period[id];
    const double d = dist[id];
    const Index h0 = s.vertex_halfedge(v);
    Index h = h0;
    do {
      const Index w = s.head(h);
      if (w == q.root) {
        if (may_return[v] && parent[id] >= 0 && (!labelled || may_return[v] - 1 != label[id])) {
          const int closed = periods_after(p, h);
          const bool ok = accept(closed);
          const double total = d + length[s.edge(h)];
          if (ok && total < best) best = total, best_state = id;
        }
      } else if (!q.blocked[w]) {
        reach(w, periods_after(p, h), d + length[s.edge(h)], id, label[id]);
      }
      h = s.next_around(h);
    } while (h != h0);
  }
  if (best_state < 0) return std::nullopt;
  ArcResult result;
  result.length = best;
  result.states = vertex.size();
  for (std::int32_t t = best_state; t >= 0; t = parent[t]) result.loop.push_back(vertex[t]);
  result.loop.push_back(q.root);
  std::reverse(result.loop.begin(), result.loop.end());
  return result;
}

}  // namespace homap::cut_detail
