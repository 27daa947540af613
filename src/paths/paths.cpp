#include "homap/paths.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>

#include "homap/error.h"
#include "paths/covering_search.h"

namespace homap {
namespace {

std::string format_vector(const Eigen::VectorXi& h) {
  return fmt::format("({})", fmt::join(std::vector<int>(h.data(), h.data() + h.size()), ", "));
}

void check_class_size(const HomologyBasis& basis, const Eigen::VectorXi& h, const char* what) {
  if (h.size() != Index(basis.loops.size()))
    throw InputError(fmt::format("{}: the class has {} coordinates but the basis has {} loops", what, h.size(),
                                 basis.loops.size()));
}

void check_vertex(const Surface& s, Index v, const char* what, const char* role) {
  if (v < 0 || v >= s.num_vertices())
    throw InputError(fmt::format("{}: {} vertex {} is out of range (surface '{}' has {} vertices)", what, role, v,
                                 s.source(), s.num_vertices()));
}

/// Up to `count` vertices of `candidates`, spread by farthest-point sampling on the surface graph, starting at
/// the candidate closest to `seed`.
std::vector<Index> farthest_point_sample(const Surface& s, const detail::SurfaceGraph& graph,
                                         const std::vector<Index>& candidates, Index seed, int count) {
  std::vector<Index> chosen;
  if (candidates.empty()) return chosen;
  std::vector<double> nearest(candidates.size(), std::numeric_limits<double>::infinity());
  Index next = candidates.front();
  if (seed >= 0) {
    const auto d = detail::surface_distances(s, graph, seed);
    for (Index v : candidates)
      if (d[v] < d[next]) next = v;
  }
  while (Index(chosen.size()) < count && Index(chosen.size()) < Index(candidates.size())) {
    chosen.push_back(next);
    const auto d = detail::surface_distances(s, graph, next);
    double best = -1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      nearest[i] = std::min(nearest[i], d[candidates[i]]);
      if (nearest[i] > best) {
        best = nearest[i];
        next = candidates[i];
      }
    }
    if (best <= 0) break;
  }
  return chosen;
}

}  // namespace

Eigen::VectorXi PeriodCochains::periods_of_class(const Eigen::VectorXi& h) const {
  return intersection_form.transpose() * h;
}

Eigen::VectorXi PeriodCochains::class_of_periods(const Eigen::VectorXi& p) const {
  return intersection_form_inverse.transpose() * p;
}

PeriodCochains period_cochains(const Surface& s, const HomologyBasis& basis) {
  const int n = int(basis.loops.size());
  PeriodCochains c;
  c.intersection_form = intersection_form(s, basis.loops);
  c.intersection_form_inverse = unimodular_inverse(c.intersection_form);
  Eigen::MatrixXi eta(s.num_edges(), n);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXi dual = poincare_dual(s, basis.loops[k]);
    if (dual.size() != s.num_edges())
      throw NumericalError(fmt::format("period_cochains: poincare_dual of loop {} has {} entries, expected {}", k,
                                       dual.size(), s.num_edges()));
    eta.col(k) = dual;
  }
  c.offset.assign(s.num_edges() + 1, 0);
  for (Index e = 0; e < s.num_edges(); ++e) {
    for (int k = 0; k < n; ++k)
      if (eta(e, k) != 0) {
        c.index.push_back(k);
        c.value.push_back(eta(e, k));
      }
    c.offset[e + 1] = Index(c.index.size());
  }
  return c;
}

Eigen::VectorXi path_periods(const Surface& s, const PeriodCochains& cochains, const Path& path) {
  Eigen::VectorXi p = Eigen::VectorXi::Zero(cochains.intersection_form.rows());
  for (Index h : path) {
    if (h < 0 || h >= s.num_halfedges())
      throw InputError(fmt::format("path_periods: halfedge {} is out of range", h));
    const Index e = s.edge(h);
    for (Index t = cochains.offset[e]; t < cochains.offset[e + 1]; ++t)
      p[cochains.index[t]] += s.sign(h) * cochains.value[t];
  }
  return p;
}

Eigen::VectorXi relative_class(const Surface& s, const PeriodCochains& cochains, const Path& path) {
  return cochains.class_of_periods(path_periods(s, cochains, path));
}

double path_length(const Surface& s, const Path& path) {
  double length = 0;
  for (Index h : path) length += s.edge_length(s.edge(h));
  return length;
}

Loop shortest_loop_in_class(const Surface& s, const HomologyBasis& basis, const Eigen::VectorXi& h, Index through,
                            const LoopSearchOptions& options) {
  check_class_size(basis, h, "shortest_loop_in_class");
  if (h.isZero()) return {};
  return shortest_loop_in_class(s, basis, period_cochains(s, basis), h, through, options);
}

Loop shortest_loop_in_class(const Surface& s, const HomologyBasis& basis, const PeriodCochains& cochains,
                            const Eigen::VectorXi& h, Index through, const LoopSearchOptions& options) {
  constexpr const char* what = "shortest_loop_in_class";
  check_class_size(basis, h, what);
  if (through != -1) check_vertex(s, through, what, "start");
  if (h.isZero()) return {};
  const Eigen::VectorXi target = cochains.periods_of_class(h);
  const detail::SurfaceGraph graph(s, options.edge_lengths);

  std::vector<Index> starts;
  if (through >= 0) {
    starts.push_back(through);
  } else {
    // Every loop in the class crosses supp η_k for each k with target_k != 0; use the smallest cover.
    std::vector<Index> cover;
    for (int k = 0; k < int(target.size()); ++k) {
      if (target[k] == 0) continue;
      auto ck = detail::support_vertex_cover(s, cochains, k);
      if (cover.empty() || (!ck.empty() && ck.size() < cover.size())) cover = std::move(ck);
    }
    if (cover.empty())
      throw NumericalError(fmt::format("{}: the Poincaré duals have empty support for class {}", what,
                                       format_vector(h)));
    const Index root = basis.root >= 0 && basis.root < s.num_vertices() ? basis.root : -1;
    if (options.max_starts <= 0) {
      starts = cover;
    } else {
      if (root >= 0) starts.push_back(root);
      for (Index v : farthest_point_sample(s, graph, cover, root, options.max_starts))
        if (v != root) starts.push_back(v);
    }
  }

  std::vector<char> excluded(s.num_vertices(), 0);
  std::optional<detail::CoverSearchResult> best;
  double bound = std::numeric_limits<double>::infinity();
  // One budget for the whole call: a class whose loops are long (a large multiple) fails once, in bounded time,
  // instead of once per start.
  LoopSearchStats used;
  struct AddStats {
    const LoopSearchStats& used;
    LoopSearchStats* total;
    ~AddStats() {
      if (total) total->searches += used.searches, total->states += used.states;
    }
  } add_stats{used, options.stats};
  for (Index start : starts) {
    const std::size_t left = options.max_states > used.states ? options.max_states - used.states : 0;
    const std::string search =
        used.states == 0
            ? fmt::format("{} (class {}, start vertex {})", what, format_vector(h), start)
            : fmt::format("{} (class {}, start vertex {}; {} of the call's {} states spent on earlier starts)", what,
                          format_vector(h), start, used.states, options.max_states);
    auto found = detail::cover_loop_search(s, graph, cochains, start, target, excluded, bound, left, search, &used);
    if (found && found->length < bound) {
      bound = found->length;
      best = std::move(found);
    }
    // Every loop through `start` is accounted for: a shorter loop avoids it.
    excluded[start] = 1;
  }
  if (!best)
    throw NumericalError(fmt::format("{}: no loop found in class {} (surface '{}')", what, format_vector(h),
                                     s.source()));
  const Eigen::VectorXi check = homology_coordinates(s, basis, best->path);
  if (check != h)
    throw NumericalError(fmt::format("{}: the loop found has class {} instead of {} (surface '{}')", what,
                                     format_vector(check), format_vector(h), s.source()));
  return best->path;
}

Path shortest_path_in_class(const Surface& s, const HomologyBasis& basis, Index from, Index to,
                            const Eigen::VectorXi& h, const LoopSearchOptions& options) {
  constexpr const char* what = "shortest_path_in_class";
  check_class_size(basis, h, what);
  check_vertex(s, from, what, "source");
  check_vertex(s, to, what, "target");
  const PeriodCochains cochains = period_cochains(s, basis);
  const Eigen::VectorXi target = cochains.periods_of_class(h);
  const detail::SurfaceGraph graph(s, options.edge_lengths);
  auto found = detail::cover_search(
      s, graph, cochains,
      {.from = from,
       .to = to,
       .target_periods = target,
       .lower_bound_to_goal = detail::surface_distances(s, graph, to),
       .to_support = detail::support_distances(s, graph, cochains),
       .excluded = std::vector<char>(s.num_vertices(), 0),
       .max_states = options.max_states,
       .what = fmt::format("{} ({} -> {}, class {})", what, from, to, format_vector(h)),
       .stats = options.stats});
  if (!found)
    throw NumericalError(fmt::format("{}: no path {} -> {} found in class {}", what, from, to, format_vector(h)));
  if (path_periods(s, cochains, found->path) != target)
    throw NumericalError(fmt::format("{}: the path found has the wrong periods", what));
  return found->path;
}

std::vector<Loop> transfer_loops(const Surface& a, const HomologyBasis& basis_a, const Surface& b,
                                 const HomologyBasis& basis_b, const MatrixXi& homology_map,
                                 const std::vector<Loop>& loops_on_a, const LoopSearchOptions& options) {
  if (a.genus() != b.genus())
    throw InputError(fmt::format("transfer_loops: genus mismatch: A ('{}') has genus {}, B ('{}') has genus {}",
                                 a.source(), a.genus(), b.source(), b.genus()));
  const Index na = Index(basis_a.loops.size()), nb = Index(basis_b.loops.size());
  if (homology_map.rows() != nb || homology_map.cols() != na)
    throw InputError(fmt::format("transfer_loops: the homology map is {} x {}, expected {} x {} (2g_B x 2g_A)",
                                 homology_map.rows(), homology_map.cols(), nb, na));
  const PeriodCochains cochains_b = period_cochains(b, basis_b);
  std::vector<Loop> result;
  result.reserve(loops_on_a.size());
  for (const Loop& loop : loops_on_a) {
    const Eigen::VectorXi h_b = homology_map * homology_coordinates(a, basis_a, loop);
    result.push_back(shortest_loop_in_class(b, basis_b, cochains_b, h_b, -1, options));
  }
  return result;
}

MatrixXi cohomology_map(const MatrixXi& homology_map) {
  return unimodular_inverse(homology_map).transpose();
}

Eigen::MatrixXd transfer_cohomology_coefficients(const MatrixXi& homology_map, const Eigen::MatrixXd& x) {
  const MatrixXi mbar = cohomology_map(homology_map);
  if (x.rows() != mbar.cols())
    throw InputError(fmt::format("transfer_cohomology_coefficients: coefficients have {} rows, the map is {} x {}",
                                 x.rows(), mbar.rows(), mbar.cols()));
  return mbar.cast<double>() * x;
}

Eigen::MatrixXd transfer_turning_numbers(const MatrixXi& homology_map, const Eigen::MatrixXd& t_a) {
  const MatrixXi mbar = cohomology_map(homology_map);
  if (t_a.rows() != mbar.cols())
    throw InputError(fmt::format("transfer_turning_numbers: {} turning numbers for a {} x {} map", t_a.rows(),
                                 mbar.rows(), mbar.cols()));
  return mbar.cast<double>() * t_a;
}

MatrixXi transfer_classes(const MatrixXi& homology_map, const MatrixXi& h_a) {
  if (h_a.rows() != homology_map.cols())
    throw InputError(fmt::format("transfer_classes: classes have {} coordinates, the map is {} x {}", h_a.rows(),
                                 homology_map.rows(), homology_map.cols()));
  return homology_map * h_a;
}

}  // namespace homap
