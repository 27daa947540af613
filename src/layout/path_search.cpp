// Node-to-node shortest paths on the cut surface, optionally with prescribed periods (the homology cover).
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <unordered_map>

#include "homap/error.h"
#include "layout/embedding.h"
#include "paths/covering_search.h"

namespace homap::layout_detail {

std::optional<std::vector<Index>> shortest_node_path(const cut_detail::PeriodMesh& pm, Index from, Index to,
                                                     const std::vector<Index>& out_spokes,
                                                     const std::vector<Index>& in_spokes,
                                                     const std::vector<char>& blocked,
                                                     const Eigen::VectorXi* periods, std::size_t max_states,
                                                     const std::string& what) {
  const Surface& s = pm.surface();
  const std::vector<double> to_goal = detail::surface_distances(s, detail::SurfaceGraph(s), to);
  std::vector<char> arrives(s.num_vertices(), 0);
  for (Index w : in_spokes) arrives[w] = 1;

  // Period vectors as ids; without a constraint every state has id 0 (the plain graph).
  std::map<std::vector<int>, int> ids;
  std::vector<std::vector<int>> vectors;
  auto intern = [&](std::vector<int> p) {
    const auto [it, inserted] = ids.emplace(p, int(vectors.size()));
    if (inserted) vectors.push_back(std::move(p));
    return it->second;
  };
  const int n = periods ? int(pm.eta.cols()) : 0;
  const int zero = intern(std::vector<int>(n, 0));
  const int target = periods ? intern(std::vector<int>(periods->data(), periods->data() + n)) : zero;
  auto after = [&](int p, Index h) {
    if (n == 0 || pm.eta.row(s.edge(h)).isZero()) return p;
    std::vector<int> q = vectors[p];
    const int sign = s.sign(h);
    for (int k = 0; k < n; ++k) q[k] += sign * pm.eta(s.edge(h), k);
    return intern(std::move(q));
  };

  struct State {
    Index vertex;
    int period;
    double dist;
    std::int32_t parent;
    bool settled;
  };
  std::vector<State> states;
  std::unordered_map<std::uint64_t, std::int32_t> index;
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  auto reach = [&](Index w, int p, double d, std::int32_t parent) {
    const std::uint64_t key = std::uint64_t(p) * std::uint64_t(s.num_vertices()) + std::uint64_t(w);
    auto it = index.find(key);
    if (it == index.end()) {
      if (states.size() >= max_states)
        throw NumericalError(fmt::format("{}: the homology-cover search exceeded its budget of {} states ({}, {} "
                                         "vertices); raise it with --max-states (LayoutOptions::max_states)",
                                         what, max_states, s.source(), s.num_vertices()));
      it = index.emplace(key, std::int32_t(states.size())).first;
      states.push_back({w, p, d, parent, false});
    } else {
      State& st = states[it->second];
      if (st.settled || d >= st.dist) return;
      st.dist = d, st.parent = parent;
    }
    queue.emplace(d + to_goal[w], it->second);
  };

  double best = std::numeric_limits<double>::infinity();
  std::int32_t best_state = -1;  // the state before `to`; -2: the direct edge from -> to
  for (Index w : out_spokes) {
    const Index h = s.find_halfedge(from, w);
    if (h < 0) continue;
    const double length = s.edge_length(s.edge(h));
    if (w == to) {
      if (arrives[from] && after(zero, h) == target && length < best) best = length, best_state = -2;
    } else if (!blocked[w]) {
      reach(w, after(zero, h), length, -1);
    }
  }
  while (!queue.empty()) {
    const auto [f, id] = queue.top();
    queue.pop();
    if (f >= best) break;
    if (states[id].settled) continue;
    states[id].settled = true;
    const State st = states[id];
    const Index h0 = s.vertex_halfedge(st.vertex);
    Index h = h0;
    do {
      const Index w = s.head(h);
      const double d = st.dist + s.edge_length(s.edge(h));
      if (w == to) {
        if (arrives[st.vertex] && after(st.period, h) == target && d < best) best = d, best_state = id;
      } else if (!blocked[w]) {
        reach(w, after(st.period, h), d, id);
      }
      h = s.next_around(h);
    } while (h != h0);
  }
  if (best_state == -1) return std::nullopt;
  std::vector<Index> path{to};
  for (std::int32_t t = best_state; t >= 0; t = states[t].parent) path.push_back(states[t].vertex);
  path.push_back(from);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace homap::layout_detail
