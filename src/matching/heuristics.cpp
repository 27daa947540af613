// Primal heuristics that run on the incumbent from inside a solve (search.h): the search on the projected
// target (before the proofs on a hard instance), and the pauses of hard instances: beam search and exact
// large-neighbourhood search. Each only ever adds verified incumbents; a NumericalError just ends it.
#include <algorithm>
#include <numeric>
#include <optional>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "homap/error.h"
#include "matching/bounds.h"
#include "matching/symplectic_projection.h"
#include "matching/search.h"
#include "matching/transvections.h"
#include "matching/tuning.h"

namespace homap::matching_detail {
namespace {

/// Every k-subset of {0, …, n−1} in lexicographic order when there are at most `max` of them, else `max`
/// subsets drawn with `rng` (each sorted; repeats possible).
std::vector<std::vector<int>> column_subsets(int n, int k, size_t max, std::mt19937_64& rng) {
std::vector<std::vector<int>> subsets;
double count = 1;
for (int i = 0; i < k; ++i) count = count * (n - i) / (i + 1);
if (count <= static_cast<double>(max)) {
  std::vector<int> s(k);
  std::iota(s.begin(), s.end(), 0);
  for (;;) {
    subsets.push_back(s);
    int i = k - 1;
    while (i >= 0 && s[i] == n - k + i) --i;
    if (i < 0) break;
    ++s[i];
    for (int t = i + 1; t < k; ++t) s[t] = s[t - 1] + 1;
  }
  return subsets;
}
std::vector<int> all(n);
std::iota(all.begin(), all.end(), 0);
for (size_t q = 0; q < max; ++q) {
  for (int i = 0; i < k; ++i) std::swap(all[i], all[i + rng() % (n - i)]);
  std::vector<int> s(all.begin(), all.begin() + k);
  std::sort(s.begin(), s.end());
  subsets.push_back(std::move(s));
}
return subsets;
}

}  // namespace

/// On a hard instance (root gap > s, or the first dive out of effort), first searches the target moved onto
/// the real symplectic group (symplectic_projection.h) with a share of the time and effort, and takes every
/// matrix that search accepted as an incumbent (objective on C). The projected target drops the normal part of the
/// noise, so its optimum is found with far less search and is, up to second order, near-optimal for C too.
void Solver::search_projected_target(const MatrixXl& start) {
  // From C itself (near the group, but Kᵀ C is singular for zeroed columns) and from the integer start
  // (feasible, but a far one can stall the descent): the better end counts.
  const Eigen::MatrixXd K = problem_.K.cast<double>(), T = problem_.T.cast<double>();
  const double mu = kProjectionMerit * problem_.s;
  auto merit = [mu](const RealProjection& p) { return p.distance + mu * p.residual; };
  std::optional<RealProjection> projection = nearest_real_symplectic(problem_.G, problem_.C, K, T, problem_.C, mu);
  if (auto other = nearest_real_symplectic(problem_.G, problem_.C, K, T, start.cast<double>(), mu);
      other && (!projection || merit(*other) < merit(*projection)))
    projection = std::move(other);
  if (!projection || !projection->S.allFinite()) return;
  MatchingOptions options = opt_;
  options.runner_up = false;
  options.progress = nullptr;
  const double remaining = std::max(0.0, budget_.time_limit() - budget_.elapsed());
  const double share = budget_.dive_cut() ? kProjectedShareAfterCut : kProjectedShare;
  options.time_limit = std::max(share * remaining, remaining - kProvingReserve);
  Solver projected(problem_.G, projection->S, problem_.K, problem_.T, options);
  projected.target_ = Target::Projected;
  projected.budget_.limit_effort(kProjectedEffort);
  if (opt_.progress)  // the caller's view: best objective on C so far, this solver's clock, bound, nodes
    projected.opt_.progress = [this, &projected, best = best_objective()](double, double, double,
                                                                            long long nodes) mutable {
      if (projected.has_best()) best = std::min(best, problem_.objective(projected.best_matrix()));
      opt_.progress(budget_.elapsed(), best, lower_, budget_.nodes() + nodes);
    };
  projected.inc_->start_log();
  try {
    projected.run();
  } catch (const NumericalError&) {  // it keeps the incumbents it verified so far
  }
  budget_.add_counts(projected.budget_.nodes(), projected.budget_.ticks());
  for (const Solution& found : projected.inc_->take_log())
    if (problem_.satisfies(found.M)) insert(found.M, problem_.objective(found.M));
  if (!has_best()) return;
  MatrixXl polished = best_matrix();
  if (local_search(problem_, budget_, polished, 200, budget_.time_limit() + kGrace) && problem_.satisfies(polished))
    insert(polished, problem_.objective(polished));
}

/// On a hard instance that slack deepening has not closed after kPauseNodes of effort (or 25 % of the time
/// limit), works on the incumbent from inside the search, which then continues where it was with a
/// threshold that can only have dropped: a narrow beam and neighbourhood search, then after 10x the effort
/// (or at 50 %) wider beams. Triggering by effort, not the clock, keeps proven runs reproducible.
void Solver::improve_incumbent() {
  const bool first = budget_.start_pause();
  run_heuristics(first);
  budget_.schedule_second_pause(first);
}

void Solver::run_heuristics(bool first) {
  // The beams start from a fresh root: the search's root lists depend on how far it got, and the
  // heuristics should not (the same instance gives the same incumbents).
  const Node root = lists().fresh_root();
  const double limit = budget_.time_limit(), now = budget_.elapsed();
  try {
    if (first) {
      beam_search(root, 8, 12, now + 0.15 * limit);
      improve_by_neighbourhoods(now + 0.2 * limit);
    } else {
      for (size_t width : {32, 128}) beam_search(root, width, 12, now + 0.25 * limit);
      improve_by_neighbourhoods(now + 0.3 * limit);
    }
  } catch (const NumericalError&) {  // out of the exact entry range: stop here
  }
}

/// Beam search over columns: per depth keeps the `width` partial matrices with the smallest column bound
/// (fixed cost plus every free column's cheapest admissible point, computed exactly in the child), each
/// expanding the `branch` cheapest candidates of its most confident column. Every completed matrix is
/// recorded. A primal heuristic: the dive commits to one greedy path, the beam keeps many; exact child
/// bounds matter when the forms are far from J (listed points then rarely pair, so screens say little).
void Solver::beam_search(const Node& root, size_t width, size_t branch, double deadline) {
  Lists L = lists();
  std::vector<Node> level{root};
  while (!level.empty()) {
    std::vector<std::pair<double, Node>> children;
    std::priority_queue<double> kept;  // the `width` smallest child bounds so far
    for (Node& node : level) {
      if (checkpoint() || budget_.elapsed() > deadline) return;
      if (!node.reduced) L.reduce(node);
      const int r = static_cast<int>(node.free.size());
      if (r == 1) {
        L.ensure(node, 0, kInf, 4, 2, kBaseCap * 4);
        const Candidates& c = node.cand[0];
        for (size_t e = 0; e < c.size() && e < 4; ++e) {
          for (int l = 0; l < problem_.n; ++l) node.M(l, node.free[0]) = c.point(e, problem_.n)[l];
          record(node.M);
        }
        continue;
      }
      // Most confident column by what the lists already know (a second entry can be expensive to find).
      int p = 0;
      double best_gap = -kInf;
      for (int i = 0; i < r; ++i) {
        const Candidates& c = node.cand[i];
        const double gap = c.size() >= 2 ? c.cost[1] - c.cost[0] : c.frontier - c.lower();
        if (gap > best_gap) best_gap = gap, p = i;
      }
      // Few nodes (near the root): branch wider, the right candidate may rank far down its list.
      const size_t wide = std::max(branch, 4 * width / level.size());
      L.ensure(node, p, kInf, wide, 2, kBaseCap * 4);
      if (budget_.stopped()) return;
      for (size_t e = 0; e < node.cand[p].size() && e < wide; ++e) {
        // Cheap lower bound first (listed points), then exact column bounds, abandoning the child once
        // it cannot make the `width` best of this level.
        const double cut = kept.size() == width ? kept.top() : kInf;
        if (screen(problem_, node, p, e, cut) >= cut) continue;
        Node child = L.make_child(node, p, e);
        L.reduce(child);
        double bound = child.cost;
        for (auto& c : child.cand) bound += c.lower();
        for (int i = 0; i < static_cast<int>(child.free.size()) && bound < cut; ++i) {
          Candidates& c = child.cand[i];
          if (!c.cost.empty()) continue;
          const double before = c.lower();
          L.ensure(child, i, cut - (bound - before), 1, 2, kBaseCap * 4);
          bound += (c.cost.empty() ? std::max(c.frontier, cut) : c.lower()) - before;
        }
        if (budget_.stopped()) return;
        if (!(bound < cut)) continue;
        kept.push(bound);
        if (kept.size() > width) kept.pop();
        children.emplace_back(bound, std::move(child));
      }
    }
    std::vector<size_t> order(children.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return children[x].first < children[y].first; });
    if (order.size() > width) order.resize(width);
    std::vector<Node> next;
    next.reserve(order.size());
    for (size_t q : order) {
      next.push_back(std::move(children[q].second));
      L.detach(next.back());  // the parents go with this level
    }
    level = std::move(next);
  }
}

/// incumbent and keeps strict improvements, repeating a size while it improves. Every subset when there
/// are at most kNeighbourhoods of them, else a seeded sample (deterministic). Stops at `deadline`.
void Solver::improve_by_neighbourhoods(double deadline) {
  Lists L = lists();
  std::mt19937_64 rng(0x5eed);
  const int kmax = std::min(problem_.n - 1, problem_.n <= 16 ? 4 : 3);
  const ModeScope improving(*this, Mode::Improve);
  for (int k = 2; k <= kmax; ++k) {
    bool improved = true;
    for (int pass = 0; improved && pass < 8; ++pass) {
      improved = false;
      const std::vector<std::vector<int>> subsets = column_subsets(problem_.n, k, kNeighbourhoods, rng);
      MatrixXl current;
      std::optional<MatrixXl> Ninv;
      for (const auto& subset : subsets) {
        if (budget_.stopped() || budget_.elapsed() > deadline) return;
        if (!Ninv || current != best_matrix()) {
          current = best_matrix();
          Ninv = multiply(current, problem_.Tinv);  // (MᵀK)⁻¹ = M T⁻¹ since MᵀKM = T: no elimination, no blow-up
        }
        const double before = best_objective();
        try {
          Node node = L.neighbourhood(current, *Ninv, subset);
          search(node);
        } catch (const NumericalError&) {  // entries out of exact range in this neighbourhood: skip it
        }
        if (best_objective() < before) improved = true;
      }
    }
  }
}

}  // namespace homap::matching_detail
