#include "cut_graph/arc_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>

#include "homap/error.h"
#include "paths/cover_tables.h"
#include "paths/covering_search.h"

namespace homap::cut_detail {
namespace {

/// An integer matrix Q whose real kernel is the span of `vectors` (n entries each): Q p = Q p' iff p − p' lies in
/// that span, and p is linearly independent of the vectors iff Q p ≠ 0. Exact: reduced row echelon form of the
/// vectors with integer rows (each scaled to gcd 1), then one kernel vector per free column.
RowMajorXi quotient_map(const std::vector<Eigen::VectorXi>& vectors, int n) {
  using Row = std::vector<long long>;
  auto normalize = [](Row& r) {
    long long g = 0;
    for (long long x : r) g = std::gcd(g, x);
    if (g > 1)
      for (long long& x : r) x /= g;
  };
  auto eliminate = [&](Row& r, const Row& by, int c) {  // r := by[c] r − r[c] by, zero at column c
    if (r[c] == 0) return;
    const long long a = by[c], b = r[c];
    for (int j = 0; j < n; ++j) r[j] = a * r[j] - b * by[j];
    normalize(r);
  };
  std::vector<Row> rows;
  std::vector<int> pivot;
  for (const Eigen::VectorXi& v : vectors) {
    Row r(v.data(), v.data() + n);
    for (std::size_t i = 0; i < rows.size(); ++i) eliminate(r, rows[i], pivot[i]);
    const int c = int(std::find_if(r.begin(), r.end(), [](long long x) { return x != 0; }) - r.begin());
    if (c == n) continue;  // dependent
    normalize(r);
    for (std::size_t i = 0; i < rows.size(); ++i) eliminate(rows[i], r, c);
    rows.push_back(std::move(r));
    pivot.push_back(c);
  }
  std::vector<Row> kernel;
  for (int j = 0; j < n; ++j) {
    if (std::find(pivot.begin(), pivot.end(), j) != pivot.end()) continue;
    long long scale = 1;  // x_j = scale, x_{pivot i} = −scale row_i[j] / row_i[pivot i]
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i][j] != 0) scale = std::lcm(scale, std::abs(rows[i][pivot[i]]));
    Row x(n, 0);
    x[j] = scale;
    for (std::size_t i = 0; i < rows.size(); ++i) x[pivot[i]] = -scale * rows[i][j] / rows[i][pivot[i]];
    normalize(x);
    kernel.push_back(std::move(x));
  }
  RowMajorXi q(Index(kernel.size()), n);
  for (std::size_t i = 0; i < kernel.size(); ++i)
    for (int j = 0; j < n; ++j) q(Index(i), j) = int(kernel[i][j]);
  return q;
}

}  // namespace

std::optional<ArcResult> shortest_arc(const WorkMesh& m, const ArcQuery& q) {
  const WorkMesh& s = m;
  const int n = m.width();
  // A* bound: the straight-line distance to the root (consistent; no Dijkstra over the whole surface per search).
  std::vector<double> to_root(s.num_vertices());
  for (Index v = 0; v < s.num_vertices(); ++v) to_root[v] = (s.position(v) - s.position(q.root)).norm();
  const bool labelled = !q.out_labels.empty();
  std::vector<int> may_return(s.num_vertices(), 0);  // 1 + the spoke's label (0: may not return)
  for (std::size_t i = 0; i < q.in_spokes.size(); ++i) may_return[q.in_spokes[i]] = 1 + (labelled ? q.in_labels[i] : 0);
  // A free-class search only asks whether the loop's periods are independent of the earlier loops', so its
  // states are periods modulo their span (Q p): loops that differ by earlier classes share states.
  RowMajorXi projected;
  if (q.free_class) {
    const RowMajorXi quotient = quotient_map(q.independent_of, n);
    projected = RowMajorXi::Zero(s.num_edges(), quotient.rows());
    for (Index e = 0; e < s.num_edges(); ++e)
      if (!m.eta_zero(e)) projected.row(e) = (quotient * Eigen::Map<const Eigen::VectorXi>(m.eta(e), n)).transpose();
  }
  const int width = q.free_class ? int(projected.cols()) : n;
  auto eta = [&](Index e) { return q.free_class ? projected.row(e).data() : m.eta(e); };
  std::vector<char> edge_active(s.num_edges(), 0);
  for (Index e = 0; e < s.num_edges(); ++e)
    edge_active[e] = q.free_class ? !projected.row(e).isZero() : !m.eta_zero(e);

  const Eigen::VectorXi goal = q.free_class ? Eigen::VectorXi(Eigen::VectorXi::Zero(width)) : q.target;
  detail::PeriodTable periods(width, goal);
  const int zero = periods.intern(std::vector<int>(width, 0));
  const int target = q.free_class ? -1 : periods.intern(std::vector<int>(goal.data(), goal.data() + width));
  auto accept = [&](int closed) { return q.free_class ? closed != zero : closed == target; };

  std::vector<Index> vertex;
  std::vector<int> period;
  std::vector<double> dist;
  std::vector<std::int32_t> parent;
  std::vector<char> settled;
  std::vector<int> label;
  detail::StateTable index;
  auto key = [&](Index v, int p) { return std::uint64_t(p) * std::uint64_t(s.num_vertices()) + std::uint64_t(v); };
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  // Simple searches: a state is one arc; (vertex, periods, label slot) has up to paths_per_state of them, in key
  // bits 60..62.
  const int slots = q.simple ? std::clamp(q.paths_per_state, 1, 8) : 1;
  bool exhausted = false;
  auto create = [&](std::uint64_t k, Index w, int p, double d, std::int32_t from, int l) {
    if (vertex.size() >= q.max_states) {
      if (q.simple) return void(exhausted = true);  // gives up with the best loop so far
      throw NumericalError(fmt::format(
          "{}: the homology-cover search exceeded its budget of {} states (surface '{}', {} vertices)", q.what,
          q.max_states, s.source(), s.num_vertices()));
    }
    const std::int32_t u = std::int32_t(vertex.size());
    index.insert(k, u);
    vertex.push_back(w), period.push_back(p), dist.push_back(d), parent.push_back(from), settled.push_back(0);
    label.push_back(l);
    queue.emplace(d + to_root[w], u);
  };
  auto reach = [&](Index w, int p, double d, std::int32_t from, int l) {
    std::uint64_t k = key(w, p);
    std::int32_t u = index.find(k);
    if (u >= 0 && label[u] != l) {  // a second label for this state (labelled searches)
      if (!labelled) return;
      k |= std::uint64_t(1) << 63;
      u = index.find(k);
    }
    if (u < 0) return create(k, w, p, d, from, l);
    if (label[u] != l) return;  // a third label is dropped
    std::int32_t worst = -1;    // the unsettled arc to replace (the longest)
    for (int slot = 0; slot < slots; ++slot) {
      const std::int32_t t = slot == 0 ? u : index.find(k | (std::uint64_t(slot) << 60));
      if (t < 0) return create(k | (std::uint64_t(slot) << 60), w, p, d, from, l);
      if (!settled[t] && (worst < 0 || dist[t] > dist[worst])) worst = t;
    }
    if (worst < 0 || d >= dist[worst]) return;
    dist[worst] = d, parent[worst] = from;
    queue.emplace(d + to_root[w], worst);
  };
  // Simple searches: the vertices of the arc being extended, marked with its state id.
  std::vector<std::int32_t> on_arc(q.simple ? s.num_vertices() : 0, -1);
  auto periods_after = [&](int p, Index h) {
    const Index e = s.edge(h);
    if (!edge_active[e]) return p;
    return periods.step_dense(p, e, s.sign(h), eta(e));
  };

  for (std::size_t i = 0; i < q.out_spokes.size(); ++i) {
    const Index w = q.out_spokes[i];
    const Index h = s.find_halfedge(q.root, w);
    if (h < 0 || q.blocked[w]) continue;
    reach(w, periods_after(zero, h), s.edge_length(s.edge(h)), -1, labelled ? q.out_labels[i] : 0);
  }
  double best = q.max_length;
  std::int32_t best_state = -1;
  while (!queue.empty()) {
    const auto [f, id] = queue.top();
    queue.pop();
    if (f >= best || exhausted) break;
    if (settled[id]) continue;
    settled[id] = 1;
    const Index v = vertex[id];
    const int p = period[id];
    const double d = dist[id];
    if (q.simple)
      for (std::int32_t t = id; t >= 0; t = parent[t]) on_arc[vertex[t]] = id;
    const Index h0 = s.vertex_halfedge(v);
    Index h = h0;
    do {
      const Index w = s.head(h);
      if (w == q.root) {
        if (may_return[v] && parent[id] >= 0 && (!labelled || may_return[v] - 1 != label[id])) {
          const int closed = periods_after(p, h);
          const bool ok = accept(closed);
          const double total = d + s.edge_length(s.edge(h));
          if (ok && total < best) best = total, best_state = id;
        }
      } else if (!q.blocked[w] && !(q.simple && on_arc[w] == id)) {
        reach(w, periods_after(p, h), d + s.edge_length(s.edge(h)), id, label[id]);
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
