// layout_transfer: the layout on A, its nodes on B, a spanning forest then the closing edges on B in A's cyclic
// orders and the image classes, verification.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <limits>

#include "common/union_find.h"
#include "homap/error.h"
#include "homap/layout.h"
#include "layout/embedding.h"
#include "layout/names.h"
#include "layout/placement.h"

namespace homap {
namespace {

using layout_detail::Embedding;

void check_inputs(const Surface& a, const HomologyBasis& basis_a, const Surface& b, const HomologyBasis& basis_b,
                  const MatrixXi& m) {
  if (a.genus() != b.genus())
    throw InputError(fmt::format("genus mismatch: A ({}) has genus {}, B ({}) has genus {}", a.source(), a.genus(),
                                 b.source(), b.genus()));
  const int g = a.genus();
  if (m.rows() != 2 * g || m.cols() != 2 * g)
    throw InputError(fmt::format("homology map is {} x {}, expected {} x {} for genus {}", m.rows(), m.cols(), 2 * g,
                                 2 * g, g));
  if (Index(basis_a.loops.size()) != 2 * g || Index(basis_b.loops.size()) != 2 * g)
    throw InputError("layout: the bases must have 2g loops each");
  if (m.transpose() * basis_b.intersection_form * m != basis_a.intersection_form)
    throw InputError("homology map M does not satisfy Mᵀ Ω_B M = Ω_A (orientation-reversing maps are not "
                     "supported by layout transfer)");
}

/// A spanning forest (edges in order, each kept when it joins two components) and, per other edge k from u
/// to v, its fundamental cycle: +(k+1), then the forest path from v back to u.
struct Forest {
  std::vector<int> tree_edges, cycle_edges;
  std::vector<std::vector<int>> cycles;
};

Forest fundamental_cycles(const Layout& layout) {
  Forest out;
  const int n = int(layout.nodes.size());
  UnionFind components(n);
  std::vector<std::vector<std::pair<int, int>>> adjacent(layout.nodes.size());  // (neighbour, code to go there)
  for (int k = 0; k < int(layout.edges.size()); ++k) {
    const LayoutEdge& e = layout.edges[std::size_t(k)];
    if (components.find(e.from) == components.find(e.to)) {
      out.cycle_edges.push_back(k);
      continue;
    }
    components.unite(e.from, e.to);
    out.tree_edges.push_back(k);
    adjacent[std::size_t(e.from)].emplace_back(e.to, k + 1);
    adjacent[std::size_t(e.to)].emplace_back(e.from, -(k + 1));
  }
  for (int k : out.cycle_edges) {
    const LayoutEdge& e = layout.edges[std::size_t(k)];
    // Search from u, so that walking the parents from v lists the forest path v -> u in order.
    std::vector<int> parent_code(layout.nodes.size(), 0), parent(layout.nodes.size(), -1);
    std::vector<int> stack{e.from};
    parent[std::size_t(e.from)] = e.from;
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      for (const auto& [y, code] : adjacent[std::size_t(x)])
        if (parent[std::size_t(y)] < 0) parent[std::size_t(y)] = x, parent_code[std::size_t(y)] = code, stack.push_back(y);
    }
    std::vector<int> cycle{k + 1};
    for (int x = e.to; x != e.from; x = parent[std::size_t(x)]) cycle.push_back(-parent_code[std::size_t(x)]);
    out.cycles.push_back(std::move(cycle));
  }
  return out;
}

LayoutSide finish(const Embedding& e, const PeriodCochains& cochains, const std::vector<std::vector<int>>& cycles) {
  LayoutSide side{e.pm.mesh, e.nodes, e.paths, {}, MatrixXi(cochains.intersection_form.rows(), Index(cycles.size()))};
  for (int i = 0; i < int(e.nodes.size()); ++i) side.rotation.push_back(layout_detail::node_rotation(e, i));
  for (std::size_t j = 0; j < cycles.size(); ++j)
    side.cycle_classes.col(Index(j)) = cochains.class_of_periods(layout_detail::cycle_periods(e, cycles[j]));
  return side;
}

}  // namespace

LayoutTransfer layout_transfer(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                               const HomologyBasis& basis_b, const MatrixXi& m, const Layout& layout,
                               const LayoutOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_inputs(a, basis_a, b, basis_b, m);
  validate_layout(layout, a);
  const PeriodCochains cochains_a = period_cochains(a, basis_a), cochains_b = period_cochains(b, basis_b);
  const std::size_t n = layout.edges.size();
  std::vector<int> from, to;
  for (const LayoutEdge& e : layout.edges) from.push_back(e.from), to.push_back(e.to);

  // A: the given paths, then the others as shortest paths around them, in file order.
  Embedding ea{cut_detail::period_mesh(a, cochains_a), layout.nodes, from, to, std::vector<std::vector<Index>>(n), "A"};
  for (std::size_t k = 0; k < n; ++k) ea.paths[k] = layout.edges[k].path;
  for (std::size_t k = 0; k < n; ++k) {
    if (!layout.edges[k].path.empty()) continue;
    layout_detail::PathRequest request;
    request.edge = int(k);
    request.max_states = std::numeric_limits<std::size_t>::max();  // plain Dijkstra: at most |V| states
    try {
      layout_detail::place_path(ea, request, layout_detail::edge_name(layout, int(k)) + " on A");
    } catch (const NumericalError& e) {  // no room on A: the layout's edges (in this order) do not fit
      throw InputError(fmt::format("{} (give its path, or list the edges in another order)", e.what()));
    }
  }
  const Forest forest = fundamental_cycles(layout);
  std::vector<std::vector<int>> rotation_a;
  for (int i = 0; i < int(layout.nodes.size()); ++i) rotation_a.push_back(layout_detail::node_rotation(ea, i));
  LayoutSide side_a = finish(ea, cochains_a, forest.cycles);

  // B: the forest, then the closing edges, each in the sectors of A's cyclic order and (constrained) the class
  // that makes its fundamental cycle M h_A.
  Embedding eb{cut_detail::period_mesh(b, cochains_b), {}, from, to, std::vector<std::vector<Index>>(n), "B"};
  eb.nodes = layout_detail::place_nodes(eb.pm, a, layout, options);
  std::vector<char> placed(n, 0);
  std::vector<int> order = forest.tree_edges;
  order.insert(order.end(), forest.cycle_edges.begin(), forest.cycle_edges.end());
  for (int k : order) {
    layout_detail::PathRequest request;
    request.edge = k;
    request.max_states = options.max_states;
    request.out_after = layout_detail::predecessor(rotation_a[std::size_t(from[std::size_t(k)])], placed, k + 1);
    request.in_after = layout_detail::predecessor(rotation_a[std::size_t(to[std::size_t(k)])], placed, -(k + 1));
    const auto j = std::find(forest.cycle_edges.begin(), forest.cycle_edges.end(), k) - forest.cycle_edges.begin();
    if (options.homology_constraint && j < std::ptrdiff_t(forest.cycle_edges.size())) {
      const std::vector<int>& cycle = forest.cycles[std::size_t(j)];
      request.constrained = true;
      request.periods = cochains_b.periods_of_class(m * side_a.cycle_classes.col(Index(j))) -
                        layout_detail::cycle_periods(eb, std::vector<int>(cycle.begin() + 1, cycle.end()));
    }
    layout_detail::place_path(eb, request, layout_detail::edge_name(layout, k) + " on B");
    placed[std::size_t(k)] = 1;
  }
  LayoutTransfer out{std::move(side_a), finish(eb, cochains_b, forest.cycles), forest.tree_edges, forest.cycle_edges,
                     forest.cycles, m, options.homology_constraint, true, 0.0};

  layout_detail::verify_paths(ea, "layout (" + layout.source + ")");
  layout_detail::verify_paths(eb, "layout (" + layout.source + ")");
  for (std::size_t i = 0; i < layout.nodes.size(); ++i)
    if (out.a.rotation[i] != out.b.rotation[i])
      throw NumericalError(fmt::format("layout ({}): the edges leave node {} in different cyclic orders (A {}, B {})",
                                       layout.source, i, out.a.rotation[i], out.b.rotation[i]));
  out.classes_match = out.b.cycle_classes == m * out.a.cycle_classes;
  if (options.homology_constraint && !out.classes_match)
    throw NumericalError(fmt::format("layout ({}): B's cycle classes are not M applied to A's", layout.source));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace homap
