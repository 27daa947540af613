#include "paths/covering_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "homap/error.h"
#include "paths/cover_tables.h"

namespace homap::detail {

SurfaceGraph::SurfaceGraph(const Surface& s, const std::vector<double>* lengths) {
  const Index n = s.num_vertices();
  out_offset.assign(n + 1, 0);
  for (Index h = 0; h < s.num_halfedges(); ++h) ++out_offset[s.tail(h) + 1];
  for (Index v = 0; v < n; ++v) out_offset[v + 1] += out_offset[v];
  out_halfedge.resize(s.num_halfedges());
  std::vector<Index> fill(out_offset.begin(), out_offset.end() - 1);
  for (Index h = 0; h < s.num_halfedges(); ++h) out_halfedge[fill[s.tail(h)]++] = h;
  if (lengths) {
    if (Index(lengths->size()) != s.num_edges())
      throw InputError(fmt::format("edge lengths: {} values for {} edges", lengths->size(), s.num_edges()));
    for (Index e = 0; e < s.num_edges(); ++e)
      if (!std::isfinite((*lengths)[e]) || (*lengths)[e] < 0)
        throw InputError(fmt::format("edge lengths: edge {} has length {} (must be finite and >= 0)", e,
                                     (*lengths)[e]));
    edge_length = *lengths;
    return;
  }
  edge_length.resize(s.num_edges());
  for (Index e = 0; e < s.num_edges(); ++e) edge_length[e] = s.edge_length(e);
}

std::vector<double> surface_distances(const Surface& s, const SurfaceGraph& graph, const std::vector<Index>& sources) {
  std::vector<double> dist(s.num_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (Index source : sources) {
    dist[source] = 0;
    queue.emplace(0.0, source);
  }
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

std::vector<Index> support_vertex_cover(const Surface& s, const PeriodCochains& c, int k) {
  std::vector<Index> support;
  std::vector<int> count(s.num_vertices(), 0);
  for (Index e = 0; e < s.num_edges(); ++e)
    for (Index t = c.offset[e]; t < c.offset[e + 1]; ++t)
      if (c.index[t] == k && c.value[t] != 0) {
        support.push_back(e);
        ++count[s.E()(e, 0)];
        ++count[s.E()(e, 1)];
      }
  // Start from all endpoints, then drop vertices (fewest support edges first) whose support edges all have
  // their other endpoint still chosen.
  std::vector<Index> order;
  for (Index v = 0; v < s.num_vertices(); ++v)
    if (count[v] > 0) order.push_back(v);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return count[a] > count[b]; });
  std::vector<char> chosen(s.num_vertices(), 0);
  for (Index v : order) chosen[v] = 1;
  std::vector<std::vector<Index>> incident(s.num_vertices());
  for (Index e : support) {
    incident[s.E()(e, 0)].push_back(e);
    incident[s.E()(e, 1)].push_back(e);
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Index v = *it;
    const bool redundant = std::all_of(incident[v].begin(), incident[v].end(), [&](Index e) {
      return chosen[s.E()(e, 0) == v ? s.E()(e, 1) : s.E()(e, 0)] != 0;
    });
    if (redundant) chosen[v] = 0;
  }
  std::vector<Index> cover;
  for (Index v : order)
    if (chosen[v]) cover.push_back(v);
  return cover;
}

std::vector<double> support_distances(const Surface& s, const SurfaceGraph& graph, const PeriodCochains& c) {
  const int n = int(c.intersection_form.rows());
  std::vector<double> out(std::size_t(s.num_vertices()) * n, 0.0);
  for (int k = 0; k < n; ++k) {
    const std::vector<Index> cover = support_vertex_cover(s, c, k);
    if (cover.empty()) continue;  // bound 0 (never used: no period can change)
    const std::vector<double> d = surface_distances(s, graph, cover);
    for (Index v = 0; v < s.num_vertices(); ++v) out[std::size_t(v) * n + k] = d[v];
  }
  return out;
}

namespace {

/// The settled-or-labelled states of one search, indexed densely in creation order, with the state budget and
/// the work counters (added to `stats` on every exit, including the budget error).
class StateStore {
 public:
  StateStore(const Surface& s, std::size_t max_states, const std::string& what, LoopSearchStats* stats)
      : s_(s),
        nv_(std::uint64_t(s.num_vertices())),
        max_states_(std::min<std::size_t>(max_states, std::numeric_limits<std::int32_t>::max())),  // int32 ids
        what_(what),
        stats_(stats) {}
  ~StateStore() {
    if (stats_) {
      ++stats_->searches;
      stats_->states += vertex.size();
    }
  }
  std::uint64_t key(int p, Index v) const { return std::uint64_t(p) * nv_ + std::uint64_t(v); }
  std::int32_t find(int p, Index v) const { return table_.find(key(p, v)); }
  std::int32_t create(Index v, int p, double d, std::int32_t par, Index h) {
    if (vertex.size() >= max_states_)
      throw NumericalError(fmt::format(
          "{}: the homology-cover search exceeded its budget of {} states before reaching the requested class "
          "(surface '{}', {} vertices); raise the budget (CLI --max-states, LoopSearchOptions::max_states, Python "
          "max_states) or ask for a class with shorter representatives",
          what_, max_states_, s_.source(), s_.num_vertices()));
    const auto id = std::int32_t(vertex.size());
    vertex.push_back(v);
    period.push_back(p);
    dist.push_back(d);
    parent.push_back(par);
    via.push_back(h);
    settled.push_back(0);
    table_.insert(key(p, v), id);
    return id;
  }
  /// Lowers the distance of state u if d improves it and u is not settled; true when it did.
  bool relax(std::int32_t u, double d, std::int32_t par, Index h) {
    if (settled[u] || d >= dist[u]) return false;
    dist[u] = d;
    parent[u] = par;
    via[u] = h;
    return true;
  }
  /// State (w, q) reached at distance d from state par by halfedge h: created, or relaxed when d is shorter.
  /// The state's index, or -1 when it is settled or already as near.
  std::int32_t reach(Index w, int q, double d, std::int32_t par, Index h) {
    const std::int32_t u = find(q, w);
    if (u < 0) return create(w, q, d, par, h);
    return relax(u, d, par, h) ? u : -1;
  }
  /// Halfedges of the tree path from the root state to state t.
  Path tree_path(std::int32_t t) const {
    Path path;
    for (; parent[t] >= 0; t = parent[t]) path.push_back(via[t]);
    std::reverse(path.begin(), path.end());
    return path;
  }

  std::vector<Index> vertex, via;  // via: halfedge that reached the state
  std::vector<std::int32_t> parent, period;
  std::vector<double> dist;
  std::vector<char> settled;

 private:
  const Surface& s_;
  std::uint64_t nv_;
  std::size_t max_states_;
  const std::string& what_;
  LoopSearchStats* stats_;
  StateTable table_;
};

/// Calls step(h, w, q, dw) for every halfedge h out of state (v, p) at distance d: w = head of h, q = its period,
/// dw = d + edge length. Vertices flagged in `excluded` are skipped unless they are `endpoint`.
template <class Step>
void for_each_step(const Surface& s, const SurfaceGraph& graph, const PeriodCochains& cochains,
                   PeriodTable& periods, const std::vector<char>& excluded, Index endpoint, Index v, int p,
                   double d, Step&& step) {
  for (Index t = graph.out_offset[v]; t < graph.out_offset[v + 1]; ++t) {
    const Index h = graph.out_halfedge[t];
    const Index w = s.head(h);
    if (excluded[w] && w != endpoint) continue;
    const Index e = s.edge(h);
    const int q = cochains.offset[e] == cochains.offset[e + 1] ? p : periods.step(p, e, s.sign(h), cochains);
    step(h, w, q, d + graph.edge_length[e]);
  }
}

}  // namespace

std::optional<CoverSearchResult> cover_search(const Surface& s, const SurfaceGraph& graph,
                                              const PeriodCochains& cochains, const CoverSearchQuery& query) {
  const Index from = query.from, to = query.to;
  const Eigen::VectorXi& target_periods = query.target_periods;
  const std::vector<double>& lower_bound_to_goal = query.lower_bound_to_goal;
  const std::vector<double>& to_support = query.to_support;
  const std::vector<char>& excluded = query.excluded;
  const double length_bound = query.length_bound;
  const int n = int(target_periods.size());
  PeriodTable periods(n, target_periods);
  // A* bound: plain distance to the goal, and for every period still wrong the detour through its support.
  auto lower_bound = [&](Index w, int q) {
    double bound = lower_bound_to_goal[w];
    if (!to_support.empty()) {
      const double* dw = to_support.data() + std::size_t(w) * n;
      const double* dgoal = to_support.data() + std::size_t(to) * n;
      for (auto [k, end] = periods.mismatched(q); k != end; ++k) bound = std::max(bound, dw[*k] + dgoal[*k]);
    }
    return bound;
  };
  const int zero = periods.intern(std::vector<int>(n, 0));
  const int target = periods.intern(std::vector<int>(target_periods.data(), target_periods.data() + n));
  StateStore states(s, query.max_states, query.what, query.stats);

  using Item = std::pair<double, std::int32_t>;  // (dist + lower bound, state)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.emplace(lower_bound(from, zero), states.create(from, zero, 0.0, -1, -1));
  while (!queue.empty()) {
    const auto [f, id] = queue.top();
    queue.pop();
    if (states.settled[id]) continue;
    if (f >= length_bound) return std::nullopt;
    states.settled[id] = 1;
    const Index v = states.vertex[id];
    const int p = states.period[id];
    const double d = states.dist[id];
    if (p == target && v == to) return CoverSearchResult{states.tree_path(id), d, states.vertex.size()};
    for_each_step(s, graph, cochains, periods, excluded, to, v, p, d, [&](Index h, Index w, int q, double dw) {
      const double fw = dw + lower_bound(w, q);
      if (fw >= length_bound) return;
      if (const std::int32_t u = states.reach(w, q, dw, id, h); u >= 0) queue.emplace(fw, u);
    });
  }
  return std::nullopt;
}

std::optional<CoverSearchResult> cover_loop_search(const Surface& s, const SurfaceGraph& graph,
                                                   const PeriodCochains& cochains, Index start,
                                                   const Eigen::VectorXi& target_periods,
                                                   const std::vector<char>& excluded, double length_bound,
                                                   std::size_t max_states, const std::string& what,
                                                   LoopSearchStats* stats) {
  const int n = int(target_periods.size());
  PeriodTable periods(n, target_periods);
  const int zero = periods.intern(std::vector<int>(n, 0));
  StateStore states(s, max_states, what, stats);
  auto settled_state = [&](int p, Index v) {
    const std::int32_t id = states.find(p, v);
    return id >= 0 && states.settled[id] ? id : -1;
  };

  // Deck symmetry: d(x, (start, p*)) = d(x - p*, (start, 0)), so one Dijkstra tree from (start, 0) serves as both
  // the forward and the backward search of a bidirectional search, which stops at half the loop length.
  double best = length_bound;
  std::int32_t best_forward = -1, best_backward = -1;
  Index best_edge = -1;
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.emplace(0.0, states.create(start, zero, 0.0, -1, -1));
  while (!queue.empty()) {
    const auto [d, id] = queue.top();
    queue.pop();
    if (states.settled[id]) continue;
    if (2 * d >= best) break;
    states.settled[id] = 1;
    const Index v = states.vertex[id];
    const int p = states.period[id];
    for_each_step(s, graph, cochains, periods, excluded, start, v, p, d, [&](Index h, Index w, int q, double dw) {
      // Forward: this state, then h, then the mirror of (w, q) backwards to the goal.
      if (const std::int32_t m = settled_state(periods.shifted(q, -1), w); m >= 0 && dw + states.dist[m] < best) {
        best = dw + states.dist[m];
        best_forward = id, best_backward = m, best_edge = h;
      }
      // Backward: this state is the mirror of (v, p + p*); (w, q + p*) reached forward, then h reversed.
      if (const std::int32_t f = settled_state(periods.shifted(q, +1), w); f >= 0 && dw + states.dist[f] < best) {
        best = dw + states.dist[f];
        best_forward = f, best_backward = id, best_edge = s.opposite(h);
      }
      if (2 * dw >= best) return;
      if (const std::int32_t u = states.reach(w, q, dw, id, h); u >= 0) queue.emplace(dw, u);
    });
  }
  if (best_edge < 0) return std::nullopt;
  // Tree path to the forward state, the meeting halfedge, then the backward state's tree path reversed.
  CoverSearchResult result{states.tree_path(best_forward), best, states.vertex.size()};
  result.path.push_back(best_edge);
  const Path back = states.tree_path(best_backward);
  for (auto it = back.rbegin(); it != back.rend(); ++it) result.path.push_back(s.opposite(*it));
  return result;
}

}  // namespace homap::detail
