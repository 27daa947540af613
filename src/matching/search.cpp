// Depth-first search of one node (search.h): column and pair bounds, the branching column or the excess split,
// the children in order of their screened bounds; and what every search step shares: the checkpoint, the
// threshold, the incumbents.
#include <algorithm>
#include <cmath>
#include <vector>

#include "matching/bounds.h"
#include "matching/search.h"
#include "matching/transvections.h"
#include "matching/tuning.h"

namespace homap::matching_detail {

bool Solver::checkpoint() {
  if (budget_.stopped()) return true;
  budget_.poll(limits());
  if (on_checkpoint_) on_checkpoint_();
  if (role_ == Role::Main && budget_.pause_due()) improve_incumbent();
  report_progress(false);
  return budget_.stopped();
}

Budget::Limits Solver::limits() const {
  Budget::Limits limits;
  limits.clock = mode_ != Mode::UnlimitedDive;
  if (mode_ == Mode::Dive && target_ == Target::C) limits.dive_effort = kDiveEffortPerColumn * problem_.n;
  return limits;
}

void Solver::report_progress(bool force, long long nodes) {
  if (!opt_.progress) return;
  ProgressState& p = *progress_;
  if (!force && budget_.elapsed() - p.last.load(std::memory_order_relaxed) < 0.5) return;  // the common case
  std::lock_guard<std::mutex> lock(p.mutex);
  const double t = budget_.elapsed();
  if (!force && t - p.last.load(std::memory_order_relaxed) < 0.5) return;
  p.last.store(t, std::memory_order_relaxed);
  p.last_nodes = std::max(p.last_nodes, nodes);
  opt_.progress(t, best_objective(), lower_, p.last_nodes);
}

double Solver::threshold() const {
  const double best = best_objective();  // infinite while there is none
  if (mode_ == Mode::Improve) return best;
  if (opt_.runner_up && budget_.optimum_proven())  // the runner-up is searched once the optimum is proven
    return std::min({level_, best + ru_gap_, second_objective()});
  return std::min(level_, best);
}

void Solver::record(const MatrixXl& M) {
  if (!problem_.satisfies(M)) return;  // cannot happen by construction; never keep an unverified matrix
  if (!insert(M, problem_.objective(M))) return;
  MatrixXl L = M;
  if (local_search(problem_, budget_, L) && problem_.satisfies(L)) insert(L, problem_.objective(L));
  if (opt_.runner_up) {  // seed the runner-up threshold near the new best
    const auto N = best_neighbor(problem_, best_matrix());
    if (N && problem_.satisfies(*N)) insert(*N, problem_.objective(*N));
  }
}

void Solver::search(Node& node) {
  budget_.count_node();
  if (checkpoint()) return;
  Lists L = lists();
  const bool dive = diving();
  const int r = static_cast<int>(node.free.size());
  const double thr = threshold();
  double total = node.cost;
  for (auto& c : node.cand) total += c.lower();
  if (total >= thr) return;
  for (int i = 0; i < r; ++i) {  // every column needs a candidate (else its bound is the frontier)
    Candidates& c = node.cand[i];
    if (!c.cost.empty()) continue;
    const double before = c.lower();
    if (dive)  // the dive backtracks past columns it cannot fill cheaply
      L.ensure(node, i, kInf, 1, 2, kBaseCap * 4);
    else
      L.ensure(node, i, thr - (total - before), 1);
    if (budget_.stopped()) return;
    total += c.lower() - before;
    if (total >= thr) return;
  }
  if (!node.reduced) L.reduce(node);

  if (r == 1) {  // a line of solutions: every coset point satisfies all constraints
    Candidates& c = node.cand[0];
    if (!dive) L.ensure(node, 0, thr - node.cost);
    for (size_t e = 0; e < c.size() && !budget_.stopped(); ++e) {
      if (node.cost + c.cost[e] >= threshold()) break;
      for (int l = 0; l < problem_.n; ++l) node.M(l, node.free[0]) = c.point(e, problem_.n)[l];
      record(node.M);
      if (dive) {
        found_ = true;
        return;
      }
    }
    return;
  }

  // Pair bound where the column bound leaves room: prunes, and bounds the other columns of a branch.
  PairBounds pb;
  const bool pairs = !dive && r >= 3 && thr - total > kPairSlack * problem_.s;
  if (pairs) {
    if (!pair_bounds(L, node, thr, total, pb)) return;
    if (budget_.stopped()) return;
    if (node.cost + pb.half >= thr) return;
  }
  // Lower bound of Σ_{k≠i} f_k; with many columns the pair version only for the branching column (the
  // column choice then uses column bounds).
  auto others = [&](int i, bool chosen) {
    if (pairs && (chosen || r <= kPairOthersAll)) return pair_others(node, total, pb, i);
    return total - node.cost - node.cand[i].lower();
  };

  // Candidates of column i below `budget`; if the list is incomplete, extrapolated by the ball volume
  // ~ radius^{d/2} (plus 1e6 when ranking columns, so complete ones come first).
  auto count_below = [&](int i, double budget, double incomplete) {
    const Candidates& c = node.cand[i];
    double count = static_cast<double>(std::lower_bound(c.cost.begin(), c.cost.end(), budget) - c.cost.begin());
    if (c.frontier < budget) {
      const double d = static_cast<double>(node.B.cols());
      count = incomplete + (count + 1) * std::pow(budget / std::max(c.frontier, 1e-12 * problem_.s), d / 2);
    }
    return count;
  };
  std::vector<double> budgets(r, kInf);  // thr − cost − (bound of the other columns)
  if (!dive)
    for (int i = 0; i < r; ++i) budgets[i] = thr - node.cost - others(i, false);

  // Excess split: with L_k the column bounds and S = thr − cost − Σ L_k, the first column q of least
  // excess x = f_q − L_q in a completion below thr has x < S / r, and every other column k has
  // f_k >= L_k + x (its floor in the child; > for k before q). Branching over q and its points of excess
  // < S / r covers every completion and enumerates r small balls instead of one large one (a column's ball
  // grows like its budget^{d/2}). Single-column branching is only counted exactly (full budgets
  // enumerated) when it might compete.
  bool split = false;
  double excess = 0, split_count = kInf;
  if (!dive && r >= kSplitColumns) {
    double columns = node.cost;
    for (const auto& c : node.cand) columns += c.lower();
    excess = (thr - columns) / r;
    split_count = 0;
    double single = kInf;  // estimated from the lists as they are
    for (int i = 0; i < r; ++i) {
      const double budget = std::min(budgets[i], node.cand[i].lower() + excess);
      L.ensure(node, i, budget, SIZE_MAX, 2, kBaseCap);
      if (budget_.stopped()) return;
      split_count += count_below(i, budget, 1e6);
      single = std::min(single, count_below(i, budgets[i], 0));
    }
    split = single >= kSplitClear * split_count;
  }

  // Otherwise the branching column: fewest candidates within its budget (forced columns first), ties →
  // most confident; the split still wins if its children count is lower.
  int p = 0;
  double best_count = kInf, best_gap = -kInf;
  for (int i = 0; i < r && !split; ++i) {
    Candidates& c = node.cand[i];
    double count;
    if (dive) {
      L.ensure(node, i, kInf, 2, 2, kBaseCap * 4);  // a second entry only ranks columns: capped
      count = 0;
    } else {
      // Only a column with at most min(best count, split count) candidates can be chosen: listing one more
      // than that settles it (the same choices as counting every column to its budget, far less listing).
      const double enough = std::min(best_count, split_count);
      L.ensure(node, i, budgets[i], enough < 1e15 ? static_cast<size_t>(enough) + 1 : SIZE_MAX, 2, kBaseCap);
      count = count_below(i, budgets[i], 1e6);
    }
    if (budget_.stopped()) return;
    L.pull(node, i, kInf, 2);  // the tie-break looks at the second point
    const double gap = c.size() >= 2 ? c.cost[1] - c.cost[0] : (c.frontier - c.lower());
    if (count < best_count || (count == best_count && gap > best_gap)) {
      p = i;
      best_count = count;
      best_gap = gap;
    }
  }
  split = split || split_count < kSplitGain * best_count;

  struct Child {
    double bound;
    int column;
    bool split;  // column has the least excess (the others get floors)
    size_t entry;
  };
  std::vector<Child> children;
  std::vector<double> lower(r, 0);
  // Floors of the other columns when column q, the first one of least excess, takes its e-th point: at
  // excess 0 (ties are the rule there: near the optimum every column takes its cheapest point) the
  // columns before q are strictly above their bound, else each branch would cover the optimum again.
  // Other ties only duplicate work, so floors are lowered by a rounding margin.
  auto split_floors = [&](int q, size_t e) {
    std::vector<double> f(r, -kInf);
    const double x = node.cand[q].cost[e] - node.cand[q].lower();
    for (int k = 0; k < r; ++k) {
      if (k == q) continue;
      const double lk = node.cand[k].lower();
      if (x == 0)
        f[k] = k < q ? std::nextafter(lk, kInf) : -kInf;
      else
        f[k] = lk + x - 1e-12 * (std::abs(lk) + x + problem_.s);
    }
    return f;
  };
  if (!split) {
    Candidates& cp = node.cand[p];
    const double rest = others(p, true);
    if (dive)
      L.ensure(node, p, kInf, kDiveWidth, 2, kBaseCap * 4);
    else
      L.ensure(node, p, thr - node.cost - rest);
    if (budget_.stopped()) return;
    const size_t limit = dive ? std::min<size_t>(kDiveWidth, cp.size()) : cp.size();
    for (size_t e = 0; e < limit; ++e) {
      const double now = threshold();  // drops when a heuristic or a sibling finds a better matrix
      if (node.cost + cp.cost[e] + rest >= now) break;
      double b = screen(problem_, node, p, e, now, pairs ? &lower : nullptr);
      if (pairs && b < now) b = std::max(b, node.cost + cp.cost[e] + pair_screen(pb, p, lower));
      if (b < now) children.push_back({b, p, false, e});
      if (checkpoint()) return;
    }
  } else {
    for (int q = 0; q < r; ++q) {
      Candidates& cq = node.cand[q];
      L.ensure(node, q, std::min(budgets[q], cq.lower() + excess));
      if (budget_.stopped()) return;
      for (size_t e = 0; e < cq.size(); ++e) {
        const double now = threshold(), drop = thr - now;
        if (cq.cost[e] >= std::min(budgets[q] - drop, cq.lower() + excess - drop / r)) break;
        const std::vector<double> f = split_floors(q, e);
        double bound = screen(problem_, node, q, e, now, pairs ? &lower : nullptr, &f);
        if (pairs && bound < now) bound = std::max(bound, node.cost + cq.cost[e] + pair_screen(pb, q, lower));
        if (bound < now) children.push_back({bound, q, true, e});
        if (checkpoint()) return;
      }
    }
  }
  std::stable_sort(children.begin(), children.end(),
                   [](const Child& x, const Child& y) { return x.bound < y.bound; });
  auto expand = [&](Solver& solver, const Child& ch) {
    if (ch.bound >= solver.threshold()) return;
    const std::vector<double> f = ch.split ? split_floors(ch.column, ch.entry) : std::vector<double>();
    Node child = solver.lists().make_child(node, ch.column, ch.entry, ch.split ? &f : nullptr);
    solver.search(child);
  };
  // The root's subtrees, on threads_ threads (the root's lists are read-only from here on, so the children
  // may share them).
  if (role_ == Role::Main && mode_ == Mode::Levels && r == problem_.n) {
    search_subtrees(children.size(), [&](Solver& solver, size_t k) { expand(solver, children[k]); });
    return;
  }
  for (const Child& ch : children) {
    expand(*this, ch);
    if (budget_.stopped() || (dive && found_)) return;
  }
}

}  // namespace homap::matching_detail
