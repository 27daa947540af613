// The phases of a solve (search.h): a feasible start, the root bound, slack deepening to the proof, the
// runner-up; solve_exact is the stage's internal entry point (solver.h).
#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include "homap/error.h"
#include "matching/bounds.h"
#include "matching/search.h"
#include "matching/transvections.h"
#include "matching/tuning.h"

namespace homap::matching_detail {

Solver::Solver(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
               const MatchingOptions& options)
    : problem_(G, C, K, T),
      opt_(options),
      ru_gap_(options.runner_up_gap * problem_.s),
      threads_(options.threads > 0 ? options.threads
                                   : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))),
      budget_(options.time_limit, options.runner_up_time_limit) {}

SolverOutput Solver::run() {
  Node root = lists().fresh_root();

  SolverOutput out;
  // Always-available feasible start from symplectic bases of both forms (exact, before any search).
  std::optional<MatrixXl> fallback = symplectic_fallback(problem_);
  // Heuristic start: a lookahead dive with no threshold, then transvection local search. On C the dive gets
  // kDiveEffortPerColumn · n of effort: where it needs more, the dive on the projected target is both faster
  // and better, and a hard instance gets there from the fallback.
  {
    const ModeScope dive(*this, Mode::Dive);
    try {
      search(root);
    } catch (const NumericalError&) {  // the dive left the exact entry range: start from the fallback
      root = lists().fresh_root();
    }
  }
  if (budget_.dive_cut() && budget_.elapsed() <= budget_.time_limit()) {  // out of effort, not of time: hard
    budget_.resume();
    if (has_best() || fallback) search_projected_target(has_best() ? best_matrix() : *fallback);
  }
  if (fallback && (!has_best() || budget_.stopped())) {  // the dive ran out of time: polish the fallback briefly
    local_search(problem_, budget_, *fallback, 100000, std::max(budget_.time_limit(), budget_.elapsed()) + kGrace);
    if (problem_.satisfies(*fallback)) insert(*fallback, problem_.objective(*fallback));
  }
  if (!has_best()) {  // no fallback (form entries too large for exact reduction): let the dive finish
    budget_.resume();
    {
      const ModeScope dive(*this, Mode::UnlimitedDive);
      search(root);
    }
    budget_.mark_stopped(budget_.elapsed() > budget_.time_limit());
  }
  if (!has_best()) throw NumericalError("matching: no feasible matrix found (symplectic basis out of range)");
  out.first_incumbent_objective = best_objective();

  // Root bound (columns, then pairs). A large gap to the incumbent marks a hard instance, on which slack
  // deepening yields twice to the primal heuristics (improve_incumbent).
  double columns = 0;  // valid whatever the lists hold: each lower() bounds its column
  for (const auto& c : root.cand) columns += c.lower();
  Lists L = lists();
  const double base =
      budget_.stopped() ? std::min(columns, best_objective()) : root_bound(L, root, best_objective());
  lower_ = std::min(base, best_objective());
  bool cut_off = lower_ >= opt_.cutoff;
  const bool hard = !budget_.stopped() && best_objective() - base > kPairSlack * problem_.s;
  if (hard) {
    if (target_ == Target::C && !budget_.dive_cut()) search_projected_target(best_matrix());
    budget_.schedule_first_pause();
  }
  bool optimum_proven = false;
  bool runner_up_proven = false;
  // One pass over the current level; false when lattice entries leave the exact range (then stop with what is
  // certified).
  auto search_level = [&] {
    try {
      search(root);
      return true;
    } catch (const NumericalError&) {
      return false;
    }
  };
  for (double slack = problem_.s / 4; !cut_off && !budget_.stopped();) {
    level_ = base + slack;
    if (!search_level() || budget_.stopped()) break;
    double reached = threshold();
    if (!optimum_proven && (best_objective() < level_ || reached < level_)) {
      optimum_proven = true;
      budget_.prove_optimum();
      // The proof ran with the incumbent as threshold; the runner-up needs the same level again above it
      // (searching both at once would make the proof explore up to best + gap).
      if (opt_.runner_up) {
        if (!search_level() || budget_.stopped()) break;
        reached = threshold();
      }
    }
    if (!opt_.runner_up || reached < level_ || second_objective() < level_) runner_up_proven = true;
    lower_ = optimum_proven ? best_objective() : std::max(lower_, level_);
    report_progress(true);
    if (!optimum_proven && lower_ >= opt_.cutoff) {
      cut_off = true;
      break;
    }
    if (optimum_proven && runner_up_proven) break;
    if (!std::isfinite(level_)) break;
    slack *= 2;
  }
  const std::optional<Solution>&best = inc_->best(), &second = inc_->second();  // no other thread left
  out.best = best->M;
  out.objective = best->objective;
  out.lower_bound = optimum_proven ? best->objective : std::min(lower_, best->objective);
  out.optimal = optimum_proven;
  out.cut_off = cut_off && !optimum_proven;
  out.runner_up_proven = runner_up_proven && optimum_proven;
  if (second && second->objective < best->objective + ru_gap_) {
    out.second = second->M;
    out.second_objective = second->objective;
  } else {
    out.second_objective = best->objective + ru_gap_;
  }
  out.nodes = budget_.nodes();
  out.unit = problem_.s;
  out.proof_seconds = optimum_proven ? budget_.proven_at() : budget_.elapsed();
  return out;
}

SolverOutput solve_exact(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
                         const MatchingOptions& options) {
  Solver solver(G, C, K, T, options);
  return solver.run();
}

}  // namespace homap::matching_detail
