#pragma once
// Column-wise branch and bound for min Σ_j (m_j − c_j)ᵀ G (m_j − c_j) s.t. M Ω_A Mᵀ = Ω_B.
// With K = Ω_B⁻¹, T = Ω_A⁻¹ the constraint reads m_iᵀ K m_j = T_ij (i < j): once the columns in F are fixed,
// every free column lies in an affine sublattice z0_j + L_F, L_F = {z : m_iᵀ K z = 0, i ∈ F}. A node keeps, per
// free column, the admissible points of its coset sorted by cost up to a frontier (inherited by children by
// filtering), which gives exact per-column lower bounds; the outer loop deepens the threshold (ISD).
// Design notes: ../shared/design/exact-solver.md; docs/solver.md.
//
// Solver is the search's state, one per thread of a solve (the root's subtrees run on worker copies). Its
// parts live in rooms of their own:
//   search.cpp       depth-first search of a node (bounds, branching, children), the checkpoint, incumbents
//   solve_exact.cpp  the phases of a solve: start, root bound, slack deepening, runner-up
//   heuristics.cpp   primal heuristics: projected target, beam search, neighbourhood search (pauses)
//   subtrees.cpp     the root's subtrees on threads, committed in order (deterministic)
// and what they use: candidates.h (lists at a node), bounds.h, transvections.h, budget.h (time and effort),
// incumbents.h, progress.h, tuning.h (the tuned constants).
#include <Eigen/Core>
#include <functional>
#include <memory>

#include "homap/matching.h"
#include "matching/budget.h"
#include "matching/candidates.h"
#include "matching/incumbents.h"
#include "matching/problem.h"
#include "matching/progress.h"
#include "matching/solver.h"

namespace homap::matching_detail {

class Solver final : public Checkpoint {
 public:
  Solver(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
         const MatchingOptions& options);

  SolverOutput run();

  /// Polls the budget (Budget::poll), then, on the main solver outside the root's subtrees, runs a heuristics
  /// pause if one is due (improve_incumbent), and reports progress. True once the budget has stopped.
  bool checkpoint() override;

 private:
  /// What search() does at a node.
  enum class Mode {
    Dive,           // greedy lookahead: the first completion counts; the first dive on C is cut by effort
    UnlimitedDive,  // the same, ignoring the time limit (no fallback matrix: something must be found)
    Levels,         // slack deepening: everything below the threshold (the proofs)
    Improve,        // neighbourhood search: only strictly better matrices than the best
  };
  /// Who this solver is among the threads of a solve.
  enum class Role {
    Main,       // pauses for heuristics at checkpoints, reports progress (its budget holds the effort limit)
    Committer,  // the main solver while the root's subtrees run: pauses start at commits instead
    Worker,     // searches subtrees or a pause for the main solver: no pauses, no reports
  };
  /// Which target the objective measures.
  enum class Target {
    C,          // the caller's
    Projected,  // the projection onto the real symplectic group (search_projected_target): no nested one
  };
  /// Sets the mode for a scope.
  class ModeScope {
   public:
    ModeScope(Solver& solver, Mode mode) : solver_(solver), saved_(solver.mode_) { solver.mode_ = mode; }
    ~ModeScope() { solver_.mode_ = saved_; }
    ModeScope(const ModeScope&) = delete;
    ModeScope& operator=(const ModeScope&) = delete;

   private:
    Solver& solver_;
    Mode saved_;
  };
  struct Result;  // subtrees.cpp

  // search.cpp
  void search(Node& node);
  double threshold() const;
  bool diving() const { return mode_ == Mode::Dive || mode_ == Mode::UnlimitedDive; }
  Budget::Limits limits() const;
  Lists lists() { return Lists(problem_, budget_, *this); }
  /// Keeps a verified new incumbent, polishes it and seeds the runner-up beside it.
  void record(const MatrixXl& M);
  void report_progress(bool force) { report_progress(force, budget_.nodes()); }
  void report_progress(bool force, long long nodes);
  bool insert(const MatrixXl& M, double objective) { return inc_->insert(M, objective); }
  bool has_best() const { return inc_->has_best(); }
  double best_objective() const { return inc_->best_objective(); }
  double second_objective() const { return inc_->second_objective(); }
  MatrixXl best_matrix() const { return inc_->best_matrix(); }

  // heuristics.cpp
  void search_projected_target(const MatrixXl& start);
  void improve_incumbent();
  void run_heuristics(bool first);
  void beam_search(const Node& root, size_t width, size_t branch, double deadline);
  void improve_by_neighbourhoods(double deadline);

  // subtrees.cpp
  void search_subtrees(size_t count, const std::function<void(Solver&, size_t)>& task);
  std::unique_ptr<Solver> worker_copy() const;
  void restart_from(const Snapshot& start);
  Result harvest();
  void take(const Result& res);

  Problem problem_;
  MatchingOptions opt_;
  double ru_gap_ = 0;  // runner_up_gap · s
  int threads_ = 1;
  Budget budget_;
  std::shared_ptr<Incumbents> inc_ = std::make_shared<Incumbents>();  // a worker's are its own
  std::shared_ptr<ProgressState> progress_ = std::make_shared<ProgressState>();
  Mode mode_ = Mode::Levels;
  Role role_ = Role::Main;
  Target target_ = Target::C;
  bool found_ = false;  // a dive completed a matrix
  double level_ = kInf, lower_ = 0;
  std::function<void()> on_checkpoint_;  // the calling thread's worker: may start the other threads
};

}  // namespace homap::matching_detail
