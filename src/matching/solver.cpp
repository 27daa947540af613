// Column-wise branch and bound for min Σ_j (m_j − c_j)ᵀ G (m_j − c_j) s.t. M Ω_A Mᵀ = Ω_B.
// With K = Ω_B⁻¹, T = Ω_A⁻¹ the constraint reads m_iᵀ K m_j = T_ij (i < j): once the columns in F are fixed,
// every free column lies in an affine sublattice z0_j + L_F, L_F = {z : m_iᵀ K z = 0, i ∈ F}. A node keeps, per
// free column, the admissible points of its coset sorted by cost up to a frontier (inherited by children by
// filtering), which gives exact per-column lower bounds; the outer loop deepens the threshold (ISD).
// Design notes: ../shared/design/exact-solver.md.
#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <atomic>
#include <climits>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <tuple>
#include <vector>

#include "homap/error.h"
#include "homap/matching.h"
#include "matching/assignment.h"
#include "matching/lattice.h"
#include "matching/symplectic_projection.h"
#include "matching/solver.h"

namespace homap::matching_detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long long kBaseCap = 4096;  // enumeration visits before a list extension is split
constexpr int kDiveWidth = 32;        // children tried per level by the heuristic dive
constexpr size_t kScreenScan = 48;    // list entries scanned per column when screening a child
constexpr double kGrace = 0.02;       // seconds past the limit the fallback's local search may use
constexpr size_t kPairList = 32;      // list entries per column that the pair bound combines
constexpr double kPairReach = 1.5;   // pair-bound lists reach this times the excess at which pairs prune
constexpr int kPairReachColumns = 8;  // ... at up to this many free columns
constexpr double kPairSlack = 1.0;    // pair bound only where the column bound leaves this slack (units of s)
constexpr int kPairOthersAll = 12;    // up to this many free columns, every column's budget uses pairs
constexpr long long kPauseNodes = 500;  // search effort before a hard instance's first heuristics pause
constexpr long long kTicksPerNode = 10;  // effort = nodes + clock checks / this (a node makes 4–14 checks;
                                         // one node screening a huge list makes millions)
constexpr size_t kNeighbourhoods = 3000;  // subsets of columns re-solved per size and pass (then sampled)
constexpr int kSplitColumns = 3;      // excess split from this many free columns
constexpr double kSplitGain = 1.0;    // ... when its children count is below this fraction of one column's
constexpr double kSplitClear = 4.0;   // ... chosen without counting one column's when listed points say so
constexpr size_t kSubtreeWindow = 16;  // root subtree k starts from the incumbents committed before k − this
constexpr long long kHeuristicsLag = 2000;     // effort committed before a heuristics pause's incumbents enter,
constexpr long long kHeuristicsLagFactor = 3;  // ... and at least this times the pause's own effort
constexpr long long kDiveEffortPerColumn = 16;  // effort of the first dive on C, per column
constexpr double kProjectionMerit = 100;     // weight (units of s) of ‖Sᵀ K S − T‖ in the projection's merit
// The projected target's search gets a share of the remaining time R (after a cut dive a larger one: its dive is
// the only one), or R − kProvingReserve when that is more: on hard instances it finds the answers (g = 12 σ = 0.4
// instance 2 after 21 s), while the C search after it needs its share of a short limit for proofs (g = 6 σ = 0.4
// within 1 s) but has not closed a hard gap with more. At most kProjectedEffort (reproducible when it binds; that
// instance needs ~25,000 nodes on S).
constexpr double kProjectedShare = 0.5;
constexpr double kProjectedShareAfterCut = 0.75;
constexpr double kProvingReserve = 15;  // seconds
constexpr long long kProjectedEffort = 200000;

struct Candidates {
  VectorXl z0;              // a point of the coset z0 + L_F
  std::vector<i64> points;  // admissible coset points, n entries each, sorted by cost
  std::vector<double> cost;
  double frontier = 0;      // every admissible point of cost < frontier is listed
  long long visits = 0;     // size of the last enumeration, to scale the next cap
  // Inherited list, filtered on demand: a child's points are the parent's points that pair to t with the
  // new column (kz = Kᵀ z) and stay admissible. Most children are pruned after their first few points, so
  // filtering whole parent lists up front was most of the search time. The parent outlives the child
  // (depth first; beam levels detach first). While a source is set, the cursor is inside it and frontier = the
  // cost at the cursor; a fully scanned source ends (seek_frontier).
  const Candidates* source = nullptr;
  size_t cursor = 0;
  double floor = -std::numeric_limits<double>::infinity();  // points below it belong to other branches
  VectorXl source_kz;
  i64 source_t = 0;
  size_t size() const { return cost.size(); }
  double lower() const { return cost.empty() ? frontier : cost.front(); }
  const i64* point(size_t e, int n) const { return points.data() + e * n; }
};

struct Node {
  std::vector<int> free;          // free columns
  std::vector<Candidates> cand;   // parallel to free
  MatrixXl M;                     // fixed columns are valid
  double cost = 0;                // Σ over fixed columns
  MatrixXl B, KB;                 // basis of L_F (n x d) and K·B
  bool reduced = false;           // B LLL-reduced, R and GBt valid
  Eigen::MatrixXd R, GBt;         // chol(BᵀGB) upper, (G B)ᵀ
};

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

i64 gcd_abs(i64 a, i64 b) {
  a = a < 0 ? -a : a;
  b = b < 0 ? -b : b;
  while (b) {
    const i64 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

}  // namespace

class Solver {
 public:
  Solver(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
         const MatchingOptions& options)
      : n_(static_cast<int>(G.rows())), G_(G), C_(C), K_(K), T_(T), opt_(options) {
    Eigen::LLT<Eigen::MatrixXd> llt(G_);
    double logdet = 0;
    for (int i = 0; i < n_; ++i) logdet += 2 * std::log(llt.matrixL()(i, i));
    s_ = std::exp(logdet / n_);
    ru_gap_ = opt_.runner_up_gap * s_;
    Tinv_ = *unimodular_inverse(T_);  // T is unimodular (validated): Ω_A
    right_dirs_ = transvection_directions(T_);
    left_dirs_ = transvection_directions(K_);
    threads_ = opt_.threads > 0 ? opt_.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    start_ = std::chrono::steady_clock::now();
    inc_ = std::make_shared<Incumbents>();
    stop_ = std::make_shared<std::atomic<bool>>(false);
  }

  /// Every column free, nothing listed yet.
  Node fresh_root() const {
    Node root;
    for (int j = 0; j < n_; ++j) root.free.push_back(j);
    root.cand.resize(n_);
    for (auto& c : root.cand) c.z0 = VectorXl::Zero(n_);
    root.M = MatrixXl::Zero(n_, n_);
    root.B = MatrixXl::Identity(n_, n_);
    root.KB = K_;
    return root;
  }

  SolverOutput run() {
    Node root = fresh_root();

    SolverOutput out;
    // Always-available feasible start from symplectic bases of both forms (exact, before any search).
    std::optional<MatrixXl> fallback = symplectic_fallback();
    // Heuristic start: a lookahead dive with no threshold, then transvection local search. On C the dive gets
    // kDiveEffortPerColumn · n of effort: where it needs more (g = 16, σ ≥ 0.3: 1,000–2,600 units, 0.7–0.9 s)
    // the dive on the projected target is both faster and better (g = 16, σ = 0.3: the planted matrix in
    // 0.1–0.2 s), and a hard instance gets there from the fallback.
    dive_ = true;
    try {
      search(root);
    } catch (const NumericalError&) {  // the dive left the exact entry range: start from the fallback
      root = fresh_root();
    }
    dive_ = false;
    if (dive_cut_ && elapsed() <= opt_.time_limit) {  // out of effort, not of time: a hard instance
      timed_out_ = false;
      *stop_ = false;
      if (has_best() || fallback) search_projected_target(has_best() ? best_matrix() : *fallback);
    }
    if (fallback && (!has_best() || timed_out_)) {  // the dive ran out of time: polish the fallback briefly
      local_search(*fallback, 100000, std::max(opt_.time_limit, elapsed()) + kGrace);
      if (satisfies(*fallback)) insert(*fallback, objective(*fallback));
    }
    if (!has_best()) {  // no fallback (form entries too large for exact reduction): let the dive finish
      timed_out_ = false;
      *stop_ = false;
      dive_ = ignore_limit_ = true;
      search(root);
      dive_ = ignore_limit_ = false;
      timed_out_ = elapsed() > opt_.time_limit;
    }
    if (!has_best()) throw NumericalError("matching: no feasible matrix found (symplectic basis out of range)");
    out.first_incumbent_objective = best_objective();

    // Root bound (columns, then pairs). A large gap to the incumbent marks a hard instance, on which slack
    // deepening yields twice to the primal heuristics (improve_incumbent).
    double columns = 0;  // valid whatever the lists hold: each lower() bounds its column
    for (const auto& c : root.cand) columns += c.lower();
    const double base = timed_out_ ? std::min(columns, best_objective()) : root_bound(root, best_objective());
    lower_ = std::min(base, best_objective());
    const bool hard = !timed_out_ && best_objective() - base > kPairSlack * s_;
    if (hard) {
      if (!projected_ && !dive_cut_) search_projected_target(best_matrix());
      pause_nodes_ = effort() + kPauseNodes;
      pause_at_ = elapsed() + 0.25 * std::max(0.0, opt_.time_limit - elapsed());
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
        improving_ = false;
        return false;
      }
    };
    for (double slack = s_ / 4; !timed_out_;) {
      level_ = base + slack;
      if (!search_level() || timed_out_) break;
      double reached = threshold();
      if (!optimum_proven && (best_objective() < level_ || reached < level_)) {
        optimum_proven = optimum_proven_ = true;
        proven_at_ = elapsed();
        // The proof ran with the incumbent as threshold; the runner-up needs the same level again above it
        // (searching both at once made the proof explore up to best + gap: 2–3x the nodes at g = 4, σ = 0.6).
        if (opt_.runner_up) {
          if (!search_level() || timed_out_) break;
          reached = threshold();
        }
      }
      if (!opt_.runner_up || reached < level_ || second_objective() < level_) runner_up_proven = true;
      lower_ = optimum_proven ? best_objective() : std::max(lower_, level_);
      report_progress(true);
      if (optimum_proven && runner_up_proven) break;
      if (!std::isfinite(level_)) break;
      slack *= 2;
    }
    const std::optional<Solution>&best = inc_->best, &second = inc_->second;  // no other thread left
    out.best = best->M;
    out.objective = best->objective;
    out.lower_bound = optimum_proven ? best->objective : std::min(lower_, best->objective);
    out.optimal = optimum_proven;
    out.runner_up_proven = runner_up_proven && optimum_proven;
    if (second && second->objective < best->objective + ru_gap_) {
      out.second = second->M;
      out.second_objective = second->objective;
    } else {
      out.second_objective = best->objective + ru_gap_;
    }
    out.nodes = nodes_;
    out.unit = s_;
    out.proof_seconds = optimum_proven ? proven_at_ : elapsed();
    return out;
  }

 private:
  struct Solution {
    MatrixXl M;
    double objective;
  };

  int n_;
  Eigen::MatrixXd G_, C_;
  MatrixXl K_, T_, Tinv_;
  std::vector<VectorXl> right_dirs_, left_dirs_;  // transvection directions (see for_each_transvection)
  MatchingOptions opt_;
  double s_ = 1, ru_gap_ = 0;
  std::chrono::steady_clock::time_point start_;
  // Progress reports: from the thread that ticks, and while the root's subtrees run (where the main solver only
  // ticks at commits, seconds apart on hard levels) also from a heartbeat thread; one report at a time.
  struct ProgressState {
    std::mutex mutex;
    std::atomic<double> last{0};       // time of the last report: written under mutex, read also without it
    long long last_nodes = 0;          // under mutex: reported node counts never decrease
    std::atomic<long long> committed_nodes{0};  // nodes_ as of the last commit (the heartbeat's count)
  };
  std::shared_ptr<ProgressState> progress_ = std::make_shared<ProgressState>();
  long long nodes_ = 0;
  bool timed_out_ = false, dive_ = false, ignore_limit_ = false, found_ = false, optimum_proven_ = false;
  bool improving_ = false;       // neighbourhood search: only strictly better matrices count
  double proven_at_ = 0;
  double enum_seconds_ = 0;      // time spent in completed enumerations (with sorting)
  long long enum_visits_ = 0;    // their visits
  double level_ = kInf, lower_ = 0;
  // The search next yields to improve_incumbent() after pause_nodes_ of effort (reproducible) or, on slow
  // instances, at pause_at_ seconds.
  double pause_at_ = kInf;
  long long pause_nodes_ = LLONG_MAX;  // in units of effort()
  long long ticks_ = 0;                // tick() calls
  long long effort() const { return nodes_ + ticks_ / kTicksPerNode; }  // deterministic, unlike the clock
  int pauses_ = 0;
  // Incumbents. The workers that search the root's subtrees each keep their own, merged in order at commits.
  struct Incumbents {
    std::mutex mutex;
    std::optional<Solution> best, second;
    std::atomic<double> best_objective{kInf}, second_objective{kInf};  // read without the lock (thresholds)
    bool log = false;                                                  // keep `accepted` (a worker's)
    std::vector<Solution> accepted;  // every insert that changed best or second, in order
  };
  std::shared_ptr<Incumbents> inc_;
  std::shared_ptr<std::atomic<bool>> stop_;  // some thread ran out of time: all stop
  bool worker_ = false;  // a worker copy: no heuristics pauses, no progress reports
  bool projected_ = false;  // searching the projected target (search_projected_target): no nested one
  long long effort_limit_ = LLONG_MAX;  // stop (like a time-out) once the committed effort reaches it
  bool effort_stopped_ = false;         // ... and drop whatever finished after that commit
  bool dive_cut_ = false;  // the first dive on C ran out of effort (run())
  bool in_subtrees_ = false;  // searching the root's subtrees: heuristics pauses come between commits
  int threads_ = 1;
  std::atomic<long long>* effort_out_ = nullptr;  // a heuristics pause's copy publishes its effort here

  bool has_best() const { return std::isfinite(best_objective()); }
  double best_objective() const { return inc_->best_objective.load(std::memory_order_relaxed); }
  double second_objective() const { return inc_->second_objective.load(std::memory_order_relaxed); }
  MatrixXl best_matrix() const {
    std::lock_guard<std::mutex> lock(inc_->mutex);
    return inc_->best->M;
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void report_progress(bool force) { report_progress(force, nodes_); }

  void report_progress(bool force, long long nodes) {
    if (!opt_.progress) return;
    ProgressState& p = *progress_;
    if (!force && elapsed() - p.last.load(std::memory_order_relaxed) < 0.5) return;  // the common case
    std::lock_guard<std::mutex> lock(p.mutex);
    const double t = elapsed();
    if (!force && t - p.last.load(std::memory_order_relaxed) < 0.5) return;
    p.last.store(t, std::memory_order_relaxed);
    p.last_nodes = std::max(p.last_nodes, nodes);
    opt_.progress(t, best_objective(), lower_, p.last_nodes);
  }

  /// While alive, reports progress every 0.5 s from its own thread (at the last commit's node count): the root's
  /// subtrees only commit when one finishes, and on hard levels one can take seconds. No thread, no heartbeat.
  class Heartbeat {
   public:
    explicit Heartbeat(Solver& solver) {
      if (!solver.opt_.progress) return;
      try {
        thread_ = std::thread([this, &solver] {
          std::unique_lock<std::mutex> lock(mutex_);
          while (!stopped_.wait_for(lock, std::chrono::milliseconds(500), [this] { return done_; }))
            solver.report_progress(false, solver.progress_->committed_nodes.load(std::memory_order_relaxed));
        });
      } catch (const std::system_error&) {
      }
    }
    ~Heartbeat() {
      if (!thread_.joinable()) return;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      stopped_.notify_all();
      thread_.join();
    }
    Heartbeat(const Heartbeat&) = delete;
    Heartbeat& operator=(const Heartbeat&) = delete;

   private:
    std::mutex mutex_;
    std::condition_variable stopped_;
    bool done_ = false;
    std::thread thread_;
  };

  /// Checks the clock (a few tens of ns, cheap next to any caller); true once the time limit has passed.
  /// The dive obeys it too: the symplectic fallback guarantees an incumbent.
  bool tick() {
    if (timed_out_) return true;
    const double t = elapsed();
    if (t > opt_.time_limit && !ignore_limit_) timed_out_ = true;
    if (optimum_proven_ && t > proven_at_ + opt_.runner_up_time_limit) timed_out_ = true;
    if (!ignore_limit_ && stop_->load(std::memory_order_relaxed)) timed_out_ = true;
    if (!worker_ && effort() >= effort_limit_) timed_out_ = effort_stopped_ = true;  // at a commit: reproducible
    if (dive_ && !ignore_limit_ && !projected_ && effort() >= kDiveEffortPerColumn * n_)  // the first dive on C
      timed_out_ = dive_cut_ = true;
    if (timed_out_) *stop_ = true;  // the other threads stop at their next tick
    ++ticks_;
    if (effort_out_) effort_out_->store(effort(), std::memory_order_relaxed);
    if (!worker_ && !in_subtrees_ && pause_due()) improve_incumbent();
    report_progress(false);
    return timed_out_;
  }

  /// On a hard instance (root gap > s, or the first dive out of effort), first searches the target moved onto
  /// the real symplectic group (symplectic_projection.h) with a share of the time and effort, and takes every matrix that
  /// search accepted as an incumbent (objective on C). The projected target drops the normal part of the
  /// noise, so its optimum is found with far less search and is, up to second order, near-optimal for C too.
  void search_projected_target(const MatrixXl& start) {
    // From C itself (near the group, but Kᵀ C is singular for zeroed columns) and from the integer start
    // (feasible, but a far one can stall the descent): the better end counts.
    const Eigen::MatrixXd K = K_.cast<double>(), T = T_.cast<double>();
    const double mu = kProjectionMerit * s_;
    auto merit = [mu](const RealProjection& p) { return p.distance + mu * p.residual; };
    std::optional<RealProjection> projection = nearest_real_symplectic(G_, C_, K, T, C_, mu);
    if (auto other = nearest_real_symplectic(G_, C_, K, T, start.cast<double>(), mu);
        other && (!projection || merit(*other) < merit(*projection)))
      projection = std::move(other);
    if (!projection || !projection->S.allFinite()) return;
    MatchingOptions options = opt_;
    options.runner_up = false;
    options.progress = nullptr;
    const double remaining = std::max(0.0, opt_.time_limit - elapsed());
    const double share = dive_cut_ ? kProjectedShareAfterCut : kProjectedShare;
    options.time_limit = std::max(share * remaining, remaining - kProvingReserve);
    Solver projected(G_, projection->S, K_, T_, options);
    projected.projected_ = true;
    projected.effort_limit_ = kProjectedEffort;
    if (opt_.progress)  // the caller's view: best objective on C so far, this solver's clock, bound, nodes
      projected.opt_.progress = [this, &projected, best = best_objective()](double, double, double,
                                                                              long long nodes) mutable {
        if (projected.has_best()) best = std::min(best, objective(projected.best_matrix()));
        opt_.progress(elapsed(), best, lower_, nodes_ + nodes);
      };
    projected.inc_->log = true;
    try {
      projected.run();
    } catch (const NumericalError&) {  // it keeps the incumbents it verified so far
    }
    nodes_ += projected.nodes_;
    ticks_ += projected.ticks_;
    for (const Solution& found : projected.inc_->accepted)
      if (satisfies(found.M)) insert(found.M, objective(found.M));
    if (!has_best()) return;
    MatrixXl polished = best_matrix();
    if (local_search(polished, 200, opt_.time_limit + kGrace) && satisfies(polished))
      insert(polished, objective(polished));
  }

  /// On a hard instance that slack deepening has not closed after kPauseNodes of effort (or 25 % of the time
  /// limit), works on the incumbent from inside the search, which then continues where it was with a
  /// threshold that can only have dropped: a narrow beam and neighbourhood search, then after 10x the effort
  /// (or at 50 %) wider beams. Triggering by effort, not the clock, keeps proven runs reproducible.
  void improve_incumbent() {
    const bool first = start_pause();
    run_heuristics(first);
    schedule_second_pause(first);
  }

  /// No further pause until one is scheduled; true for the first pause.
  bool start_pause() {
    pause_at_ = kInf;
    pause_nodes_ = LLONG_MAX;
    return pauses_++ == 0;
  }

  bool pause_due() const {
    return !timed_out_ && !optimum_proven_ && (elapsed() > pause_at_ || effort() >= pause_nodes_);
  }

  void schedule_second_pause(bool first) {
    if (!first) return;
    pause_nodes_ = effort() + 10 * kPauseNodes;
    pause_at_ = std::max(0.5 * opt_.time_limit, elapsed());
  }

  void run_heuristics(bool first) {
    // The beams start from a fresh root: the search's root lists depend on how far it got, and the
    // heuristics should not (the same instance gives the same incumbents).
    const Node root = fresh_root();
    // A heuristic that runs out of the exact entry range just stops: it only ever adds verified incumbents.
    try {
      run_heuristics(root, first);
    } catch (const NumericalError&) {
      improving_ = false;
    }
  }

  void run_heuristics(const Node& root, bool first) {
    const double limit = opt_.time_limit, now = elapsed();
    if (first) {
      beam_search(root, 8, 12, now + 0.15 * limit);
      improve_by_neighbourhoods(now + 0.2 * limit);
    } else {
      for (size_t width : {32, 128}) beam_search(root, width, 12, now + 0.25 * limit);
      improve_by_neighbourhoods(now + 0.3 * limit);
    }
  }

  /// Enumeration visits (with their sorting) that fit in the remaining time at the rate seen so far, so an
  /// enumeration finished just before the deadline is not followed by a long sort past it.
  long long affordable_visits() const {
    if (enum_visits_ < kBaseCap || !(enum_seconds_ > 0)) return LLONG_MAX;
    double deadline = std::min(opt_.time_limit, pause_at_);
    if (optimum_proven_) deadline = std::min(deadline, proven_at_ + opt_.runner_up_time_limit);
    const double remaining = std::max(0.0, deadline - elapsed());
    const double affordable = static_cast<double>(enum_visits_) / enum_seconds_ * remaining;
    return affordable > 1e15 ? LLONG_MAX : std::max(kBaseCap, static_cast<long long>(affordable));
  }

  double threshold() const {
    const double best = best_objective();  // infinite while there is none
    if (improving_) return best;
    if (opt_.runner_up && optimum_proven_)  // the runner-up is searched once the optimum is proven
      return std::min({level_, best + ru_gap_, second_objective()});
    return std::min(level_, best);
  }

  /// (z − c_j)ᵀ G (z − c_j). The one formula for a column's cost: lists, bounds and frontiers compare these
  /// values, so every caller must get bitwise the same number for the same point.
  double column_cost(int j, const i64* z) const {
    constexpr int kStack = 64;  // n = 2g <= 64 without allocating
    double stack[kStack];
    std::vector<double> heap(n_ > kStack ? n_ : 0);
    double* e = n_ > kStack ? heap.data() : stack;
    const double* c = C_.col(j).data();
    for (int a = 0; a < n_; ++a) e[a] = static_cast<double>(z[a]) - c[a];
    double total = 0;
    for (int a = 0; a < n_; ++a) {
      const double* g = G_.col(a).data();  // G symmetric: column a is row a
      double row = 0;
      for (int b = 0; b < a; ++b) row += g[b] * e[b];
      total += e[a] * (2 * row + g[a] * e[a]);
    }
    return total;
  }

  double objective(const MatrixXl& M) const {
    double total = 0;
    for (int j = 0; j < n_; ++j) total += column_cost(j, M.col(j).data());
    return total;
  }

  bool satisfies(const MatrixXl& M) const {
    const MatrixXl KM = multiply(K_, M);
    return multiply(M.transpose(), KM) == T_;
  }

  /// Σ_l a[l] b[l] in 64-bit arithmetic, or nullopt on overflow or beyond ±2^62 (the hot loops of list
  /// filtering; callers fall back to 128 bits).
  std::optional<i64> dot64(const i64* a, const i64* b) const {
    long long acc = 0;
    for (int l = 0; l < n_; ++l) {
      long long p;
      if (__builtin_mul_overflow(a[l], b[l], &p) || __builtin_add_overflow(acc, p, &acc)) return std::nullopt;
    }
    if (acc >= (i64{1} << 62) || acc <= -(i64{1} << 62)) return std::nullopt;
    return acc;
  }

  /// Σ_l a[l] b[l] exactly.
  i128 dot128(const i64* a, const i64* b) const {
    i128 v = 0;
    for (int l = 0; l < n_; ++l) v += static_cast<i128>(a[l]) * b[l];
    return v;
  }

  /// Σ_l a[l] b[l] == t exactly (a value too large to store is simply not t).
  bool dot_equals(const i64* a, const i64* b, i64 t) const {
    if (const auto fast = dot64(a, b)) return *fast == t;
    return dot128(a, b) == t;
  }

  /// Kᵀ z, so that zᵀ K z' = (Kᵀ z) · z'.
  VectorXl pairing_vector(const i64* z) const {
    VectorXl kz(n_);
    for (int l = 0; l < n_; ++l) kz(l) = narrow(dot128(z, K_.col(l).data()));
    return kz;
  }

  bool admissible(const MatrixXl& KB, const i64* z) const {
    i64 g = 0;
    for (Eigen::Index k = 0; k < KB.cols(); ++k) {
      const i64* column = KB.col(k).data();
      const auto fast = dot64(z, column);
      g = gcd_abs(g, fast ? *fast : narrow(dot128(z, column)));
      if (g == 1) return true;
    }
    return false;
  }

  i64 pairing(const VectorXl& kz, const i64* z) const { return narrow(dot128(kz.data(), z)); }  // zᵀ K z', kz = Kᵀ z

  /// zᵀ K z' == t with kz = Kᵀ z.
  bool pairs_to(const VectorXl& kz, const i64* z, i64 t) const { return dot_equals(kz.data(), z, t); }

  // ---- incumbents ---------------------------------------------------------------------------------------

  bool insert(const MatrixXl& M, double obj) {
    Incumbents& sh = *inc_;
    std::lock_guard<std::mutex> lock(sh.mutex);
    auto& best = sh.best;
    auto& second = sh.second;
    if ((best && best->M == M) || (second && second->M == M)) return false;
    const bool better = !best || obj < best->objective;
    if (better) {
      second = std::move(best);
      best = Solution{M, obj};
    } else if (!second || obj < second->objective) {
      second = Solution{M, obj};
    } else {
      return false;
    }
    sh.best_objective = best->objective;
    sh.second_objective = second ? second->objective : kInf;
    if (sh.log) sh.accepted.push_back(Solution{M, obj});
    return better;
  }

  void record(const MatrixXl& M) {
    if (!satisfies(M)) return;  // cannot happen by construction; never keep an unverified matrix
    if (!insert(M, objective(M))) return;
    MatrixXl L = M;
    if (local_search(L) && satisfies(L)) insert(L, objective(L));
    if (opt_.runner_up) {  // seed the runner-up threshold near the new best
      const auto N = best_neighbor(best_matrix());
      if (N && satisfies(*N)) insert(*N, objective(*N));
    }
  }

  struct Transvection {
    int side, i, j, sign;  // side 0: M(I + k v vᵀ T), 1: (I + k v vᵀ K)M; v = d_i (+ sign·d_j if j ≠ i)
  };

  /// Calls visit(A, Bc, t) for every symplectic transvection M ← M(I + k v vᵀ T) (columns change by
  /// k r_j a with a = M v, r = Tᵀ v) and M ← (I + k u uᵀ K) M (a = u, r_j = uᵀ K m_j), with v, u ∈ {d_i,
  /// d_i ± d_j} over the unit vectors and a symplectic basis of the side's form (for forms far from J the
  /// unit vectors alone miss the moves that matter): the objective changes by A k² + 2 Bc k. visit returns
  /// false to stop. a and r are linear in v, so A and Bc of every pair come from m x m Gram matrices of the
  /// directions' a_i, r_i (O(1) per move; transvection_vectors() gives the exact a, r of a chosen one).
  template <class Visit>
  void for_each_transvection(const MatrixXl& M, Visit&& visit) const {
    const Eigen::MatrixXd D = G_ * (M.cast<double>() - C_);  // column j: G (m_j − c_j)
    const MatrixXl KMt = multiply(K_, M).transpose();
    for (int side = 0; side < 2; ++side) {
      const std::vector<VectorXl>& dirs = side == 0 ? right_dirs_ : left_dirs_;
      const int m = static_cast<int>(dirs.size());
      MatrixXl V(n_, m);
      for (int i = 0; i < m; ++i) V.col(i) = dirs[i];
      const Eigen::MatrixXd A = (side == 0 ? multiply(M, V) : V).cast<double>();
      const Eigen::MatrixXd R = (side == 0 ? multiply(T_.transpose(), V) : multiply(KMt, V)).cast<double>();
      const Eigen::MatrixXd PA = A.transpose() * G_ * A, PR = R.transpose() * R, Q = A.transpose() * D * R;
      for (int i = 0; i < m; ++i)
        for (int j = i; j < m; ++j)
          for (int sign = (i == j ? 1 : -1); sign <= 1; sign += 2) {
            double aGa = PA(i, i), rr = PR(i, i), Bc = Q(i, i);
            if (j != i) {
              if (dirs[i] == -sign * dirs[j]) continue;  // v = 0
              aGa += 2 * sign * PA(i, j) + PA(j, j);
              rr += 2 * sign * PR(i, j) + PR(j, j);
              Bc += sign * (Q(i, j) + Q(j, i)) + Q(j, j);
            }
            if (!visit(aGa * rr, Bc, Transvection{side, i, j, sign})) return;
          }
    }
  }

  /// The exact a, r of a transvection of M (see for_each_transvection).
  std::pair<VectorXl, VectorXl> transvection_vectors(const MatrixXl& M, const Transvection& t) const {
    const std::vector<VectorXl>& dirs = t.side == 0 ? right_dirs_ : left_dirs_;
    VectorXl v = dirs[t.i];
    if (t.j != t.i) v += t.sign * dirs[t.j];
    if (t.side == 0) return {multiply(M, MatrixXl(v)), multiply(MatrixXl(T_.transpose()), MatrixXl(v))};
    return {v, multiply(MatrixXl(multiply(K_, M).transpose()), MatrixXl(v))};
  }

  /// Unit vectors, then the rows of a symplectic basis of `form` that are not unit vectors.
  static std::vector<VectorXl> transvection_directions(const MatrixXl& form) {
    const int n = static_cast<int>(form.rows());
    std::vector<VectorXl> dirs;
    for (int i = 0; i < n; ++i) dirs.push_back(VectorXl::Unit(n, i));
    try {
      const MatrixXl V = symplectic_basis(form);
      for (int i = 0; i < n; ++i) {
        const VectorXl w = V.row(i).transpose();
        if ((w.array() != 0).count() > 1) dirs.push_back(w);
      }
    } catch (const NumericalError&) {  // entries out of range: unit vectors only
    }
    return dirs;
  }

  void apply_transvection(MatrixXl& M, const VectorXl& a, const VectorXl& r, i64 k) const {
    for (int c = 0; c < n_; ++c)
      for (int row = 0; row < n_; ++row)
        M(row, c) = narrow(static_cast<i128>(M(row, c)) + static_cast<i128>(k) * r(c) * a(row));
  }

  /// M = V_Kᵀ V_T^{-T} with V_K K V_Kᵀ = J = V_T T V_Tᵀ, so Mᵀ K M = V_T⁻¹ J V_T^{-T} = T exactly; with
  /// V_T⁻¹ = −T V_Tᵀ J (no elimination, whose intermediates can overflow) M = −V_Kᵀ J V_T T. Nullopt if
  /// the bases outgrow the exact entry range (only for forms with large entries; the dive remains).
  std::optional<MatrixXl> symplectic_fallback() const {
    try {
      const MatrixXl VK = symplectic_basis(K_), VT = symplectic_basis(T_);
      const MatrixXl J = canonical_symplectic_form(n_ / 2).cast<i64>();
      MatrixXl M = multiply(multiply(multiply(VK.transpose(), J), VT), T_);
      M = -M;
      if (satisfies(M)) return M;
    } catch (const NumericalError&) {
    }
    return std::nullopt;
  }

  /// Greedy descent by transvections, each with its optimal integer k; stops after max_rounds moves or
  /// once `deadline` seconds have elapsed (infinite: only the round count limits it).
  bool local_search(MatrixXl& M, int max_rounds = 200, double deadline = kInf) const {
    bool any = false;
    if (std::isinf(deadline)) deadline = opt_.time_limit + kGrace;
    for (int round = 0; round < max_rounds && elapsed() <= deadline; ++round) {
      std::optional<Transvection> move;
      i64 k_best = 0;
      for_each_transvection(M, [&](double A, double Bc, const Transvection& t) {
        const double kd = std::round(-Bc / A);
        if (kd == 0 || std::abs(kd) > 1e6 || A * kd * kd + 2 * Bc * kd >= -1e-9 * (s_ + std::abs(Bc))) return true;
        move = t, k_best = static_cast<i64>(kd);
        return false;
      });
      if (!move) break;
      const auto [a, r] = transvection_vectors(M, *move);
      apply_transvection(M, a, r, k_best);
      any = true;
    }
    return any;
  }

  /// The cheapest transvection neighbour of M (k ≠ 0): a good runner-up candidate.
  std::optional<MatrixXl> best_neighbor(const MatrixXl& M) const {
    double best = kInf;
    std::optional<Transvection> move;
    i64 k_best = 0;
    for_each_transvection(M, [&](double A, double Bc, const Transvection& t) {
      double kd = std::round(-Bc / A);
      if (kd == 0) kd = Bc > 0 ? -1 : 1;
      if (std::abs(kd) > 1e6) return true;
      const double delta = A * kd * kd + 2 * Bc * kd;
      if (delta < best) best = delta, move = t, k_best = static_cast<i64>(kd);
      return true;
    });
    if (!move) return std::nullopt;
    const auto [a, r] = transvection_vectors(M, *move);
    MatrixXl N = M;
    apply_transvection(N, a, r, k_best);
    return N;
  }

  // ---- root bound and neighbourhood search ----------------------------------------------------------------

  /// max(column bound, pair bound) at the root, as a certified lower bound of the optimum given that the
  /// incumbent costs thr (min with thr: the pair lists only cover points below thr).
  double root_bound(Node& root, double thr) {
    if (!root.reduced) reduce(root);
    double total = root.cost;
    for (int i = 0; i < static_cast<int>(root.free.size()); ++i) {
      if (root.cand[i].cost.empty()) ensure(root, i, thr - total, 1);
      if (timed_out_) return 0;
      total += root.cand[i].lower();
    }
    // As in the search: pairs only where the column bound leaves room (easy instances skip the work).
    if (total >= thr - kPairSlack * s_ || root.free.size() < 3) return std::min(total, thr);
    PairBounds pb;
    if (!pair_bounds(root, thr, total, pb)) return thr;
    if (timed_out_) return std::min(total, thr);
    return std::min(thr, std::max(total, root.cost + pb.half));
  }

  /// Beam search over columns: per depth keeps the `width` partial matrices with the smallest column bound
  /// (fixed cost plus every free column's cheapest admissible point, computed exactly in the child), each
  /// expanding the `branch` cheapest candidates of its most confident column. Every completed matrix is
  /// recorded. A primal heuristic: the dive commits to one greedy path, the beam keeps many; exact child
  /// bounds matter when the forms are far from J (listed points then rarely pair, so screens say little).
  void beam_search(const Node& root, size_t width, size_t branch, double deadline) {
    std::vector<Node> level{root};
    while (!level.empty()) {
      std::vector<std::pair<double, Node>> children;
      std::priority_queue<double> kept;  // the `width` smallest child bounds so far
      for (Node& node : level) {
        if (tick() || elapsed() > deadline) return;
        if (!node.reduced) reduce(node);
        const int r = static_cast<int>(node.free.size());
        if (r == 1) {
          ensure(node, 0, kInf, 4, 2, kBaseCap * 4);
          const Candidates& c = node.cand[0];
          for (size_t e = 0; e < c.size() && e < 4; ++e) {
            for (int l = 0; l < n_; ++l) node.M(l, node.free[0]) = c.point(e, n_)[l];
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
        ensure(node, p, kInf, wide, 2, kBaseCap * 4);
        if (timed_out_) return;
        for (size_t e = 0; e < node.cand[p].size() && e < wide; ++e) {
          // Cheap lower bound first (listed points), then exact column bounds, abandoning the child once
          // it cannot make the `width` best of this level.
          const double cut = kept.size() == width ? kept.top() : kInf;
          if (screen(node, p, e, cut) >= cut) continue;
          Node child = make_child(node, p, e);
          reduce(child);
          double bound = child.cost;
          for (auto& c : child.cand) bound += c.lower();
          for (int i = 0; i < static_cast<int>(child.free.size()) && bound < cut; ++i) {
            Candidates& c = child.cand[i];
            if (!c.cost.empty()) continue;
            const double before = c.lower();
            ensure(child, i, cut - (bound - before), 1, 2, kBaseCap * 4);
            bound += (c.cost.empty() ? std::max(c.frontier, cut) : c.lower()) - before;
          }
          if (timed_out_) return;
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
        detach(next.back());  // the parents go with this level
      }
      level = std::move(next);
    }
  }

  /// The node whose free columns are `subset`, all others fixed to M's. M is unimodular, so the lattice
  /// {z : m_iᵀ K z = 0, i ∉ subset} is spanned by the columns `subset` of N⁻¹, N = MᵀK, and m_j lies in
  /// free column j's coset.
  Node neighbourhood(const MatrixXl& M, const MatrixXl& Ninv, const std::vector<int>& subset) const {
    Node node;
    node.M = M;
    node.free = subset;
    node.cand.resize(subset.size());
    node.B.resize(n_, static_cast<Eigen::Index>(subset.size()));
    std::vector<char> in(n_, 0);
    for (size_t i = 0; i < subset.size(); ++i) {
      in[subset[i]] = 1;
      node.cand[i].z0 = M.col(subset[i]);
      node.B.col(static_cast<Eigen::Index>(i)) = Ninv.col(subset[i]);
    }
    node.KB = multiply(K_, node.B);
    for (int j = 0; j < n_; ++j)
      if (!in[j]) node.cost += column_cost(j, M.col(j).data());
    return node;
  }

  /// Large-neighbourhood search: re-solves k columns exactly (k = 2, 3, 4) with the others fixed to the
  /// incumbent and keeps strict improvements, repeating a size while it improves. Every subset when there
  /// are at most kNeighbourhoods of them, else a seeded sample (deterministic). Stops at `deadline`.
  void improve_by_neighbourhoods(double deadline) {
    std::mt19937_64 rng(0x5eed);
    const int kmax = std::min(n_ - 1, n_ <= 16 ? 4 : 3);
    improving_ = true;
    for (int k = 2; k <= kmax; ++k) {
      bool improved = true;
      for (int pass = 0; improved && pass < 8; ++pass) {
        improved = false;
        const std::vector<std::vector<int>> subsets = column_subsets(n_, k, kNeighbourhoods, rng);
        MatrixXl current;
        std::optional<MatrixXl> Ninv;
        for (const auto& subset : subsets) {
          if (timed_out_ || elapsed() > deadline) {
            improving_ = false;
            return;
          }
          if (!Ninv || current != best_matrix()) {
            current = best_matrix();
            Ninv = multiply(current, Tinv_);  // (MᵀK)⁻¹ = M T⁻¹ since MᵀKM = T: no elimination, no blow-up
          }
          const double before = best_objective();
          try {
            Node node = neighbourhood(current, *Ninv, subset);
            search(node);
          } catch (const NumericalError&) {  // entries out of exact range in this neighbourhood: skip it
          }
          if (best_objective() < before) improved = true;
        }
      }
    }
    improving_ = false;
  }

  // ---- lattice work at a node ---------------------------------------------------------------------------

  void reduce(Node& node) const {
    lll_reduce(node.B, G_);
    node.KB = multiply(K_, node.B);
    const Eigen::MatrixXd Bd = node.B.cast<double>();
    const Eigen::MatrixXd GB = G_ * Bd;
    Eigen::LLT<Eigen::MatrixXd> llt(Bd.transpose() * GB);
    if (llt.info() != Eigen::Success) throw NumericalError("matching: sublattice Gram matrix is not positive definite");
    node.R = llt.matrixU();
    node.GBt = GB.transpose();
    node.reduced = true;
    for (size_t i = 0; i < node.free.size(); ++i) {  // recenter z0 near the target (keeps numbers small)
      auto& c = node.cand[i];
      const Eigen::VectorXd y = center(node, node.free[i], c.z0);
      VectorXl shift(y.size());
      for (Eigen::Index k = 0; k < y.size(); ++k) {
        if (!(std::abs(y(k)) < 1e9)) throw NumericalError("matching: coset offset out of range");
        shift(k) = static_cast<i64>(std::round(y(k)));
      }
      const VectorXl moved = multiply(node.B, MatrixXl(shift));
      for (int l = 0; l < n_; ++l) c.z0(l) = narrow(static_cast<i128>(c.z0(l)) + moved(l));
    }
  }

  /// y* minimizing (z0 + B y − c_j)ᵀ G (z0 + B y − c_j) over real y.
  Eigen::VectorXd center(const Node& node, int j, const VectorXl& z0) const {
    const Eigen::VectorXd u = C_.col(j) - z0.cast<double>();
    Eigen::VectorXd y = node.GBt * u;
    node.R.transpose().triangularView<Eigen::Lower>().solveInPlace(y);
    node.R.triangularView<Eigen::Upper>().solveInPlace(y);
    return y;
  }

  /// The enumeration ball of free column i for costs below `radius`: centre y* in lattice coordinates,
  /// squared radius and residual (cost = residual + distance², the residual being the coset's distance from c_j).
  std::tuple<Eigen::VectorXd, double, double> coset_ball(const Node& node, int i, double radius) const {
    const Candidates& c = node.cand[i];
    const int j = node.free[i];
    Eigen::VectorXd y = center(node, j, c.z0);
    const Eigen::VectorXd r = C_.col(j) - c.z0.cast<double>() - node.B.cast<double>() * y;
    const double residual = std::max(0.0, r.dot(G_ * r));
    return {std::move(y), radius - residual + 1e-9 * (std::abs(radius) + s_), residual};
  }

  /// z = z0 + B a: the coset point of free column i with lattice coordinates a.
  void coset_point(const Node& node, int i, const std::vector<i64>& a, std::vector<i64>& z) const {
    const VectorXl& z0 = node.cand[i].z0;
    const Eigen::Index d = node.B.cols();
    for (int l = 0; l < n_; ++l) {
      long long v = z0(l);  // 64-bit with overflow checks; exact 128-bit only when needed
      bool fast = true;
      for (Eigen::Index k = 0; k < d && fast; ++k) {
        long long p;
        fast = !__builtin_mul_overflow(node.B(l, k), a[k], &p) && !__builtin_add_overflow(v, p, &v);
      }
      if (fast && v < kEntryLimit && v > -kEntryLimit) {
        z[l] = v;
        continue;
      }
      i128 w = z0(l);
      for (Eigen::Index k = 0; k < d; ++k) w += static_cast<i128>(node.B(l, k)) * a[k];
      z[l] = narrow(w);
    }
  }

  /// Index of the first listed point of cost >= floor.
  static size_t first_at_floor(const Candidates& c, double floor) {
    return static_cast<size_t>(std::lower_bound(c.cost.begin(), c.cost.end(), floor) - c.cost.begin());
  }

  /// Sets an inheriting list's frontier from its cursor; a fully scanned source ends (the list then continues
  /// from the source's frontier, never below the floor).
  static void seek_frontier(Candidates& c) {
    const Candidates& src = *c.source;
    if (c.cursor < src.size()) {
      c.frontier = src.cost[c.cursor];
    } else {
      c.frontier = std::max(src.frontier, c.floor);
      c.source = nullptr;
    }
  }

  /// Moves inherited points of free column i below `radius` into its list until it holds `want`.
  void pull(Node& node, int i, double radius, size_t want) const {
    Candidates& c = node.cand[i];
    while (c.source && c.size() < want) {
      const Candidates& src = *c.source;
      if (src.cost[c.cursor] >= radius) break;
      const i64* z = src.point(c.cursor, n_);
      if (pairs_to(c.source_kz, z, c.source_t) && admissible(node.KB, z)) {
        c.cost.push_back(src.cost[c.cursor]);
        c.points.insert(c.points.end(), z, z + n_);
      }
      ++c.cursor;
      seek_frontier(c);
    }
  }

  /// Pulls every inherited point, so the node no longer refers to its parent.
  void detach(Node& node) const {
    for (int i = 0; i < static_cast<int>(node.free.size()); ++i) pull(node, i, kInf, SIZE_MAX);
  }

  /// Appends the admissible coset points with frontier <= cost < radius; false if the enumeration would
  /// visit more than cap nodes (then nothing changes).
  bool extend(Node& node, int i, double radius, long long cap) {
    Candidates& c = node.cand[i];
    const int j = node.free[i];
    const auto [y, ball, residual] = coset_ball(node, i, radius);
    // residual + q (q from the enumeration) is the cost up to rounding: points clearly inside the listed
    // frontier are skipped without forming them; the others get the exact cost, as everywhere else.
    const double margin = 1e-7 * (std::abs(radius) + s_) * (1 + static_cast<double>(c.z0.squaredNorm()));
    // Chunked flat storage: ball enumerations can emit millions of points; per-point vectors cost more to
    // allocate and free than the enumeration, and regrowing one huge vector copies hundreds of MB between
    // two deadline checks.
    constexpr size_t kChunk = 4096;  // points per chunk
    std::vector<std::pair<double, size_t>> fresh;  // (cost, index): a cache-friendly sort key
    std::vector<std::vector<i64>> chunks;
    auto fresh_point = [&](size_t e) { return chunks[e / kChunk].data() + (e % kChunk) * n_; };
    std::vector<i64> z(n_);
    long long visits = 0;
    const double started = elapsed();
    const bool complete = enumerate_ball(
        node.R, y, ball, cap,
        [&](const std::vector<i64>& coef, double q) {
          if (residual + q < c.frontier - margin) return;
          coset_point(node, i, coef, z);
          const double f = column_cost(j, z.data());
          if (f >= c.frontier && f < radius && admissible(node.KB, z.data())) {
            if (fresh.size() % kChunk == 0) chunks.emplace_back().reserve(kChunk * n_);
            chunks.back().insert(chunks.back().end(), z.begin(), z.end());
            fresh.emplace_back(f, fresh.size());
          }
        },
        &visits, [this] { return tick(); });
    if (!complete || tick()) return false;  // sorting a huge list past the deadline would overrun it
    std::sort(fresh.begin(), fresh.end(), [&](const auto& x, const auto& y) {  // by cost, then lexicographically
      if (x.first != y.first) return x.first < y.first;
      const i64 *px = fresh_point(x.second), *py = fresh_point(y.second);
      return std::lexicographical_compare(px, px + n_, py, py + n_);
    });
    c.cost.reserve(c.cost.size() + fresh.size());
    c.points.reserve(c.points.size() + fresh.size() * n_);
    // A point listed by first_point sits at the old frontier and is found again: skip that copy.
    const size_t tail = !c.cost.empty() && c.cost.back() >= c.frontier ? c.size() - 1 : SIZE_MAX;
    for (const auto& [f, e] : fresh) {
      const i64* pe = fresh_point(e);
      if (tail != SIZE_MAX && f == c.cost[tail] && std::equal(pe, pe + n_, c.point(tail, n_))) continue;
      c.cost.push_back(f);
      c.points.insert(c.points.end(), pe, pe + n_);
    }
    enum_seconds_ += elapsed() - started;
    enum_visits_ += visits;
    c.frontier = radius;
    c.visits = visits;
    return true;
  }

  /// Lists the cheapest admissible point below `radius` of an empty candidate list, by a shrinking-radius
  /// search (growing balls from the frontier revisit every closer point each time, which is slow when the
  /// coset lies far from the target). False if the search hit its visit cap (nothing changes then).
  bool first_point(Node& node, int i, double radius, long long cap) {
    Candidates& c = node.cand[i];
    const int j = node.free[i];
    const auto [y, ball, residual] = coset_ball(node, i, radius);
    std::vector<i64> z(n_), coef;
    long long visits = 0;
    const double dist = closest_point(
        node.R, y, ball, cap,
        [&](const std::vector<i64>& a) {
          coset_point(node, i, a, z);
          return admissible(node.KB, z.data()) && column_cost(j, z.data()) >= c.floor;
        },
        coef, &visits, [this] { return tick(); });
    if (std::isnan(dist)) return false;
    c.visits = std::max(c.visits, visits);
    if (std::isinf(dist)) {  // no admissible point below the radius
      c.frontier = std::max(c.frontier, radius);
      return true;
    }
    coset_point(node, i, coef, z);
    const double f = column_cost(j, z.data());
    c.cost.push_back(f);
    c.points.insert(c.points.end(), z.begin(), z.end());
    c.frontier = std::max(c.frontier, f);
    return true;
  }

  /// Completes the list of candidate i below `radius`, or stops once it has `want` entries; an infinite
  /// radius grows geometrically. With max_splits, gives up after that many oversized enumerations.
  void ensure(Node& node, int i, double radius, size_t want = SIZE_MAX, int max_splits = INT_MAX,
              long long max_cap = LLONG_MAX) {
    Candidates& c = node.cand[i];
    int splits = 0;
    pull(node, i, radius, want);
    if (c.source) return;  // want points below radius, or none inherited below it
    if (c.frontier < radius && c.size() < want && !node.reduced) reduce(node);
    if (c.cost.empty() && want >= 1 && c.frontier < radius) {
      first_point(node, i, radius, std::min(max_cap, kBaseCap * 64));
      if (tick()) return;
    }
    while (c.frontier < radius && c.size() < want) {
      if (c.frontier > 1e12 * (s_ + 1)) {  // no admissible point anywhere near: a dead end
        c.frontier = kInf;
        return;
      }
      const bool grow = want != SIZE_MAX || !std::isfinite(radius);
      double target = grow ? std::min(radius, std::max(2 * c.frontier, c.frontier + s_ / 2)) : radius;
      long long cap = std::min({max_cap, std::max(kBaseCap, 4 * c.visits), affordable_visits()});
      while (!extend(node, i, target, cap)) {
        if (++splits > max_splits) return;
        const double step = (target - c.frontier) / 4;
        if (step < 1e-9 * (s_ + c.frontier))
          cap *= 4;
        else
          target = c.frontier + step;
        if (tick()) return;
      }
      if (tick()) return;
    }
  }

  /// Cheap bound for fixing column p := z: each other column's first compatible listed point (stored in
  /// lower[k] when given, for the pair screen).
  double screen(const Node& node, int p, size_t e, double thr, std::vector<double>* lower = nullptr,
                const std::vector<double>* floors = nullptr) const {
    const Candidates& cp = node.cand[p];
    const i64* z = cp.point(e, n_);
    const VectorXl kz = pairing_vector(z);
    double bound = node.cost + cp.cost[e];
    for (size_t k = 0; k < node.free.size(); ++k) {
      if (static_cast<int>(k) == p) continue;
      const Candidates& ck = node.cand[k];
      const i64 t = T_(node.free[p], node.free[k]);
      // The first compatible listed point at or above the floor, scanning at most kScreenScan entries
      // (sorted, so the entry after the scanned ones bounds any compatible point further down).
      const double floor = floors ? (*floors)[k] : -kInf;
      const size_t first = first_at_floor(ck, floor);
      const size_t scan = std::min(ck.size(), first + kScreenScan);
      double lb = std::max(floor, scan < ck.size() ? ck.cost[scan] : ck.frontier);
      for (size_t q = first; q < scan; ++q)
        if (pairs_to(kz, ck.point(q, n_), t)) {
          lb = ck.cost[q];
          break;
        }
      if (lower) (*lower)[k] = lb;
      bound += lb;
      if (bound >= thr) return kInf;
    }
    return bound;
  }

  // ---- pair bound -----------------------------------------------------------------------------------------

  struct PairBounds {
    Eigen::MatrixXd P;          // P(i, k) <= f_i + f_k for every feasible completion (free-column indices)
    double half = 0;            // ½ max derangement of P: bounds Σ_free f from below
    std::vector<double> other;  // other[i] bounds Σ_{k≠i} f_k from below
  };

  /// P(i, k) = min f_i(a) + f_k(b) over listed a, b with aᵀ K b = T_ik, capped by what an unlisted point
  /// could reach (frontier of one list plus the other's first entry). Lists are first extended to
  /// kPairList entries below each column's budget. False if some pair admits no point below thr (prune).
  bool pair_bounds(Node& node, double thr, double total, PairBounds& out) {
    const int r = static_cast<int>(node.free.size());
    std::vector<size_t> len(r);
    std::vector<double> beyond(r);            // every admissible point outside the prefix costs >= this
    std::vector<std::vector<i64>> kpoints(r);  // Kᵀ a for the prefix points a
    for (int i = 0; i < r; ++i) {
      Candidates& c = node.cand[i];
      // Entries far above the column bound rarely decide a pair (the bound prunes once the pairs average an
      // excess of 2(thr − total)/r): with few free columns lists reach 1.5 times that, at least half the slack
      // (g = 4, σ = 0.6: −25–35 % enumeration, same nodes, −20 % time). With more, the whole budget (genus 16,
      // σ = 0.1: +35 % nodes otherwise).
      const double reach = r <= kPairReachColumns ? std::max(0.5, kPairReach * 2 / r) : 1.0;
      const double radius = std::min(thr - (total - c.lower()), c.lower() + reach * (thr - total));
      ensure(node, i, radius, kPairList, 2, kBaseCap);
      if (timed_out_) return true;
      len[i] = std::min(c.size(), kPairList);
      beyond[i] = len[i] < c.size() ? c.cost[len[i]] : c.frontier;
      kpoints[i].resize(len[i] * n_);
      for (size_t e = 0; e < len[i]; ++e) {
        const VectorXl kz = pairing_vector(c.point(e, n_));
        std::copy(kz.data(), kz.data() + n_, kpoints[i].data() + e * n_);
      }
    }
    out.P = Eigen::MatrixXd::Zero(r, r);
    for (int i = 0; i < r; ++i)
      for (int k = i + 1; k < r; ++k) {
        const Candidates &ci = node.cand[i], &ck = node.cand[k];
        const i64 t = T_(node.free[i], node.free[k]);
        double best = std::min(beyond[i] + ck.lower(), ci.lower() + beyond[k]);
        for (size_t a = 0; a < len[i] && ci.cost[a] + ck.lower() < best; ++a) {
          const i64* ka = kpoints[i].data() + a * n_;
          for (size_t b = 0; b < len[k] && ci.cost[a] + ck.cost[b] < best; ++b) {
            const i64* zb = ck.point(b, n_);
            if (dot_equals(ka, zb, t)) {
              best = ci.cost[a] + ck.cost[b];
              break;
            }
          }
        }
        if (!(node.cost + best < thr)) return false;
        out.P(i, k) = out.P(k, i) = best;
      }
    out.half = 0.5 * max_derangement_weight(out.P);
    out.other.assign(r, std::numeric_limits<double>::quiet_NaN());  // filled on demand by pair_others
    return true;
  }

  /// ½ max derangement of P without row and column `skip`; with `lower`, each entry is raised to
  /// lower[a] + lower[b] (both columns' bounds in a child).
  static double half_derangement_without(const Eigen::MatrixXd& P, int skip, const std::vector<double>* lower) {
    const int r = static_cast<int>(P.rows());
    Eigen::MatrixXd Q(r - 1, r - 1);
    for (int a = 0, qa = 0; a < r; ++a) {
      if (a == skip) continue;
      for (int b = 0, qb = 0; b < r; ++b)
        if (b != skip) Q(qa, qb++) = lower && a != b ? std::max(P(a, b), (*lower)[a] + (*lower)[b]) : P(a, b);
      ++qa;
    }
    return 0.5 * max_derangement_weight(Q);
  }

  /// Lower bound of Σ_{k≠i} f_k: the column bounds, or half the max derangement of P without column i
  /// (computed once per column on demand: r of them cost O(r⁴)).
  double pair_others(const Node& node, double total, PairBounds& pb, int i) const {
    const double columns = total - node.cost - node.cand[i].lower();
    if (node.free.size() < 3) return columns;
    if (std::isnan(pb.other[i])) pb.other[i] = half_derangement_without(pb.P, i, nullptr);
    return std::max(columns, pb.other[i]);
  }

  /// Pair screen for fixing free column p: W(k, l) = max(P(k, l), lower[k] + lower[l]) over k, l ≠ p.
  double pair_screen(const PairBounds& pb, int p, const std::vector<double>& lower) const {
    return lower.size() < 3 ? 0 : half_derangement_without(pb.P, p, &lower);
  }

  /// The node with free column p fixed to its e-th candidate; `floors` (per free column) raise the children's
  /// floors (excess split).
  Node make_child(const Node& node, int p, size_t e, const std::vector<double>* floors = nullptr) const {
    const int d = static_cast<int>(node.B.cols());
    const i64* z = node.cand[p].point(e, n_);
    // w = zᵀ K B has gcd 1 (admissibility); Euclid by unimodular column operations V gives wᵀV = ±e_a.
    std::vector<i64> w(d);
    for (int k = 0; k < d; ++k) {
      i128 v = 0;
      for (int l = 0; l < n_; ++l) v += static_cast<i128>(z[l]) * node.KB(l, k);
      w[k] = narrow(v);
    }
    MatrixXl V = MatrixXl::Identity(d, d);
    int a = -1;
    for (;;) {
      a = -1;
      for (int k = 0; k < d; ++k)
        if (w[k] != 0 && (a < 0 || std::llabs(w[k]) < std::llabs(w[a]))) a = k;
      bool single = true;
      for (int k = 0; k < d; ++k) {
        if (k == a || w[k] == 0) continue;
        const i64 q = w[k] / w[a];
        w[k] -= q * w[a];
        for (int r = 0; r < d; ++r) V(r, k) = narrow(static_cast<i128>(V(r, k)) - static_cast<i128>(q) * V(r, a));
        if (w[k] != 0) single = false;
      }
      if (single) break;
    }
    if (a < 0 || std::llabs(w[a]) != 1) throw NumericalError("matching: inadmissible branching candidate");
    MatrixXl others(d, d - 1);
    for (int k = 0, o = 0; k < d; ++k)
      if (k != a) others.col(o++) = V.col(k);
    const VectorXl x = V.col(a) * w[a];
    const VectorXl Bx = multiply(node.B, MatrixXl(x));

    Node child;
    child.M = node.M;
    const int jp = node.free[p];
    for (int l = 0; l < n_; ++l) child.M(l, jp) = z[l];
    child.cost = node.cost + node.cand[p].cost[e];
    child.B = multiply(node.B, others);
    child.KB = multiply(node.KB, others);
    const VectorXl kz = pairing_vector(z);
    for (size_t k = 0; k < node.free.size(); ++k) {
      if (static_cast<int>(k) == p) continue;
      const Candidates& ck = node.cand[k];
      const int jk = node.free[k];
      const i64 t = T_(jp, jk);
      Candidates nc;
      const i64 lift = narrow(static_cast<i128>(t) - pairing(kz, ck.z0.data()));
      nc.z0.resize(n_);
      for (int l = 0; l < n_; ++l) nc.z0(l) = narrow(static_cast<i128>(ck.z0(l)) + static_cast<i128>(lift) * Bx(l));
      nc.floor = floors ? std::max(ck.floor, (*floors)[k]) : ck.floor;
      nc.source = &ck;
      nc.source_kz = kz;
      nc.source_t = t;
      nc.cursor = first_at_floor(ck, nc.floor);
      seek_frontier(nc);
      nc.visits = ck.visits;
      child.free.push_back(jk);
      child.cand.push_back(std::move(nc));
    }
    return child;
  }

  // ---- depth-first search -------------------------------------------------------------------------------

  void search(Node& node) {
    ++nodes_;
    if (tick()) return;
    const int r = static_cast<int>(node.free.size());
    const double thr = threshold();
    double total = node.cost;
    for (auto& c : node.cand) total += c.lower();
    if (total >= thr) return;
    for (int i = 0; i < r; ++i) {  // every column needs a candidate (else its bound is the frontier)
      Candidates& c = node.cand[i];
      if (!c.cost.empty()) continue;
      const double before = c.lower();
      if (dive_)  // the dive backtracks past columns it cannot fill cheaply
        ensure(node, i, kInf, 1, 2, kBaseCap * 4);
      else
        ensure(node, i, thr - (total - before), 1);
      if (timed_out_) return;
      total += c.lower() - before;
      if (total >= thr) return;
    }
    if (!node.reduced) reduce(node);

    if (r == 1) {  // a line of solutions: every coset point satisfies all constraints
      Candidates& c = node.cand[0];
      if (!dive_) ensure(node, 0, thr - node.cost);
      for (size_t e = 0; e < c.size() && !timed_out_; ++e) {
        if (node.cost + c.cost[e] >= threshold()) break;
        for (int l = 0; l < n_; ++l) node.M(l, node.free[0]) = c.point(e, n_)[l];
        record(node.M);
        if (dive_) {
          found_ = true;
          return;
        }
      }
      return;
    }

    // Pair bound where the column bound leaves room: prunes, and bounds the other columns of a branch.
    PairBounds pb;
    const bool pairs = !dive_ && r >= 3 && thr - total > kPairSlack * s_;
    if (pairs) {
      if (!pair_bounds(node, thr, total, pb)) return;
      if (timed_out_) return;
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
        count = incomplete + (count + 1) * std::pow(budget / std::max(c.frontier, 1e-12 * s_), d / 2);
      }
      return count;
    };
    std::vector<double> budgets(r, kInf);  // thr − cost − (bound of the other columns)
    if (!dive_)
      for (int i = 0; i < r; ++i) budgets[i] = thr - node.cost - others(i, false);

    // Excess split: with L_k the column bounds and S = thr − cost − Σ L_k, the first column q of least
    // excess x = f_q − L_q in a completion below thr has x < S / r, and every other column k has
    // f_k >= L_k + x (its floor in the child; > for k before q). Branching over q and its points of excess
    // < S / r covers every completion and enumerates r small balls instead of one large one (a column's ball
    // grows like its budget^{d/2}). Single-column branching is only counted exactly (full budgets
    // enumerated) when it might compete.
    bool split = false;
    double excess = 0, split_count = kInf;
    if (!dive_ && r >= kSplitColumns) {
      double columns = node.cost;
      for (const auto& c : node.cand) columns += c.lower();
      excess = (thr - columns) / r;
      split_count = 0;
      double single = kInf;  // estimated from the lists as they are
      for (int i = 0; i < r; ++i) {
        const double budget = std::min(budgets[i], node.cand[i].lower() + excess);
        ensure(node, i, budget, SIZE_MAX, 2, kBaseCap);
        if (timed_out_) return;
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
      if (dive_) {
        ensure(node, i, kInf, 2, 2, kBaseCap * 4);  // a second entry only ranks columns: capped
        count = 0;
      } else {
        // Only a column with at most min(best count, split count) candidates can be chosen: listing one more
        // than that settles it (the same choices as counting every column to its budget, far less listing).
        const double enough = std::min(best_count, split_count);
        ensure(node, i, budgets[i], enough < 1e15 ? static_cast<size_t>(enough) + 1 : SIZE_MAX, 2, kBaseCap);
        count = count_below(i, budgets[i], 1e6);
      }
      if (timed_out_) return;
      pull(node, i, kInf, 2);  // the tie-break looks at the second point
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
          f[k] = lk + x - 1e-12 * (std::abs(lk) + x + s_);
      }
      return f;
    };
    if (!split) {
      Candidates& cp = node.cand[p];
      const double rest = others(p, true);
      if (dive_)
        ensure(node, p, kInf, kDiveWidth, 2, kBaseCap * 4);
      else
        ensure(node, p, thr - node.cost - rest);
      if (timed_out_) return;
      const size_t limit = dive_ ? std::min<size_t>(kDiveWidth, cp.size()) : cp.size();
      for (size_t e = 0; e < limit; ++e) {
        const double now = threshold();  // drops when a heuristic or a sibling finds a better matrix
        if (node.cost + cp.cost[e] + rest >= now) break;
        double b = screen(node, p, e, now, pairs ? &lower : nullptr);
        if (pairs && b < now) b = std::max(b, node.cost + cp.cost[e] + pair_screen(pb, p, lower));
        if (b < now) children.push_back({b, p, false, e});
        if (tick()) return;
      }
    } else {
      for (int q = 0; q < r; ++q) {
        Candidates& cq = node.cand[q];
        ensure(node, q, std::min(budgets[q], cq.lower() + excess));
        if (timed_out_) return;
        for (size_t e = 0; e < cq.size(); ++e) {
          const double now = threshold(), drop = thr - now;
          if (cq.cost[e] >= std::min(budgets[q] - drop, cq.lower() + excess - drop / r)) break;
          const std::vector<double> f = split_floors(q, e);
          double bound = screen(node, q, e, now, pairs ? &lower : nullptr, &f);
          if (pairs && bound < now) bound = std::max(bound, node.cost + cq.cost[e] + pair_screen(pb, q, lower));
          if (bound < now) children.push_back({bound, q, true, e});
          if (tick()) return;
        }
      }
    }
    std::stable_sort(children.begin(), children.end(),
                     [](const Child& x, const Child& y) { return x.bound < y.bound; });
    auto expand = [&](Solver& solver, const Child& ch) {
      if (ch.bound >= solver.threshold()) return;
      const std::vector<double> f = ch.split ? split_floors(ch.column, ch.entry) : std::vector<double>();
      Node child = solver.make_child(node, ch.column, ch.entry, ch.split ? &f : nullptr);
      solver.search(child);
    };
    // The root's subtrees, on threads_ threads (the root's lists are read-only from here on, so the children
    // may share them).
    if (!worker_ && !dive_ && !improving_ && r == n_) {
      search_subtrees(children.size(), [&](Solver& solver, size_t k) { expand(solver, children[k]); });
      return;
    }
    for (const Child& ch : children) {
      expand(*this, ch);
      if (timed_out_ || (dive_ && found_)) return;
    }
  }

  /// Runs task(solver, k) for the root's subtrees k = 0, …, count − 1 on threads_ threads, reproducibly:
  /// subtree k starts from the incumbents as they were once subtrees 0, …, k − kSubtreeWindow − 1 were
  /// committed (in order, each with the incumbents it found), so its search depends neither on timing nor on
  /// the number of threads. A heuristics pause starts at a commit, from the incumbents then, on its own thread
  /// beside the workers, and its incumbents enter at the first commit max(kHeuristicsLag, kHeuristicsLagFactor ×
  /// its own effort) later (or at the end). Past the time limit the remaining subtrees are skipped. After an
  /// exception in subtree k, later subtrees are not committed and it is rethrown.
  template <class Task>
  void search_subtrees(size_t count, Task&& task) {
    if (count == 0) return;
    std::vector<Result> results(count);
    std::vector<std::pair<size_t, Snapshot>> snapshots{{0, snapshot()}};  // (commits, incumbents) on change
    std::mutex mutex;
    std::condition_variable committed_more;
    size_t committed = 0;
    bool committing = false;
    std::exception_ptr failure;
    std::atomic<size_t> next{0};
    struct Pause {
      std::unique_ptr<Solver> solver;
      std::thread thread;
      long long launched = 0;  // committed effort at the launch
      bool first = false;
      std::atomic<long long> effort{0};  // the heuristics' effort so far (only grows)
      std::atomic<bool> finished{false};
    };
    std::optional<Pause> pause;
    auto merge_pause = [&] {
      if (pause->thread.joinable()) pause->thread.join();
      take(pause->solver->harvest());
      schedule_second_pause(pause->first);
      pause.reset();
    };
    in_subtrees_ = true;

    // Commits finished subtrees in order; the caller holds `lock`, released while a commit runs.
    auto advance = [&](std::unique_lock<std::mutex>& lock) {
      if (committing) return;  // the committing thread picks this result up
      committing = true;
      while (committed < count && results[committed].done && !failure && !effort_stopped_) {
        Result& res = results[committed];
        lock.unlock();
        take(res);
        progress_->committed_nodes.store(nodes_, std::memory_order_relaxed);
        tick();  // the main solver's clock and progress report
        // A pause's incumbents enter at the first commit with effort >= launch + max(lag, factor · its own
        // effort E): reproducible, and the search rarely waits for it. While it runs, E so far bounds the merge
        // point from below; only when the search gets there first does the committer wait.
        while (pause) {
          const bool finished = pause->finished.load(std::memory_order_acquire);
          const long long e = pause->effort.load(std::memory_order_relaxed);
          if (effort() < pause->launched + std::max(kHeuristicsLag, kHeuristicsLagFactor * e)) break;
          if (finished) {
            merge_pause();
            break;
          }
          std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        if (!pause && pause_due()) {  // from the incumbents as committed so far
          pause.emplace();
          pause->first = start_pause();
          pause->launched = effort();
          pause->solver = worker_copy();
          Pause& p = *pause;
          p.solver->effort_out_ = &p.effort;
          auto heuristics = [&p] {
            p.solver->run_heuristics(p.first);
            p.effort = p.solver->effort();
            p.finished.store(true, std::memory_order_release);
          };
          bool started = false;
          if (threads_ > 1) try {
              p.thread = std::thread(heuristics);
              started = true;
            } catch (const std::system_error&) {  // no thread to be had: run it here (same schedule)
            }
          if (!started) heuristics();
        }
        Snapshot state = snapshot();
        lock.lock();
        if (res.error) failure = res.error;
        ++committed;
        if (!same(state, snapshots.back().second)) snapshots.emplace_back(committed, std::move(state));
        committed_more.notify_all();
      }
      committing = false;
    };
    auto loop = [&](Solver& worker) {
      // Past the time limit the remaining subtrees are skipped (a last level can have 10⁵ of them).
      for (size_t k; !stop_->load(std::memory_order_relaxed) && (k = next.fetch_add(1)) < count;) {
        std::unique_lock<std::mutex> lock(mutex);
        const size_t base = k > kSubtreeWindow ? k - kSubtreeWindow : 0;
        committed_more.wait(lock, [&] { return committed >= base || failure || stop_->load(); });
        Result res;
        if (!failure) {
          auto at = std::upper_bound(snapshots.begin(), snapshots.end(), base,
                                     [](size_t b, const auto& snap) { return b < snap.first; });
          const Snapshot start = std::prev(at)->second;
          lock.unlock();
          worker.restart_from(start);
          std::exception_ptr error;
          try {
            task(worker, k);
          } catch (...) {
            error = std::current_exception();
          }
          res = worker.harvest();
          res.error = error;
          lock.lock();
        }
        res.done = true;
        results[k] = std::move(res);
        advance(lock);
      }
    };
    const int threads = static_cast<int>(std::min<size_t>(static_cast<size_t>(threads_), count));
    std::vector<std::unique_ptr<Solver>> workers;
    for (int t = 0; t < threads; ++t) workers.push_back(worker_copy());
    progress_->committed_nodes.store(nodes_, std::memory_order_relaxed);
    const Heartbeat heartbeat(*this);  // until the subtrees are done (it reads only atomics and lower_)
    std::vector<std::thread> pool;
    std::exception_ptr crash;  // not from a subtree (allocation failure while committing)
    std::mutex crash_mutex;
    auto guarded = [&](Solver& worker) {
      try {
        loop(worker);
      } catch (...) {  // the commits may have stopped with it: wake every waiting worker
        {
          std::lock_guard<std::mutex> lock(crash_mutex);
          if (!crash) crash = std::current_exception();
        }
        {
          std::lock_guard<std::mutex> lock(mutex);
          *stop_ = true;
        }
        committed_more.notify_all();
      }
    };
    for (int t = 1; t < threads; ++t) try {
        pool.emplace_back(guarded, std::ref(*workers[t]));
      } catch (const std::system_error&) {  // the system gives no more threads: the started ones do the work
        break;
      }
    guarded(*workers[0]);
    for (auto& thread : pool) thread.join();
    // Finished after a time-out, waiting for earlier ones (after an effort stop they are dropped: which
    // of them finished depends on timing).
    for (size_t k = committed; k < count && !failure && !effort_stopped_; ++k)
      if (results[k].done) take(results[k]);
    if (pause && effort_stopped_) {
      if (pause->thread.joinable()) pause->thread.join();
      pause.reset();
    }
    if (pause) merge_pause();  // a pause still running when the subtrees ran out
    in_subtrees_ = false;
    if (crash) std::rethrow_exception(crash);
    if (failure) std::rethrow_exception(failure);
  }

  using Snapshot = std::pair<std::optional<Solution>, std::optional<Solution>>;  // best, second

  struct Result {  // of a root subtree or a heuristics pause searched by a worker copy
    std::vector<Solution> accepted;
    long long nodes = 0, ticks = 0;
    bool timed_out = false, done = false;
    std::exception_ptr error;
  };

  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(inc_->mutex);
    return {inc_->best, inc_->second};
  }

  static bool same(const Snapshot& x, const Snapshot& y) {
    auto eq = [](const std::optional<Solution>& a, const std::optional<Solution>& b) {
      return a.has_value() == b.has_value() && (!a || a->M == b->M);
    };
    return eq(x.first, y.first) && eq(x.second, y.second);
  }

  /// A copy for another thread: same problem, level and flags, shared stop flag, its own incumbents (a copy
  /// of the current ones, logged) and counters; never pauses for heuristics itself.
  std::unique_ptr<Solver> worker_copy() const {
    std::unique_ptr<Solver> w;
    {
      // Copying opt_ copies the progress callback's state, which a heartbeat's report may be changing.
      std::lock_guard<std::mutex> lock(progress_->mutex);
      w = std::make_unique<Solver>(*this);
    }
    w->worker_ = true;
    w->in_subtrees_ = false;
    w->opt_.progress = nullptr;
    w->pause_at_ = kInf;
    w->pause_nodes_ = LLONG_MAX;
    w->restart_from(snapshot());
    return w;
  }

  /// Fresh logged incumbents holding `start`, zero counters.
  void restart_from(const Snapshot& start) {
    inc_ = std::make_shared<Incumbents>();
    if (start.first) insert(start.first->M, start.first->objective);
    if (start.second) insert(start.second->M, start.second->objective);
    inc_->log = true;
    nodes_ = ticks_ = 0;
  }

  /// What a worker copy found and counted since restart_from (its log is moved out).
  Result harvest() {
    Result res;
    res.accepted = std::move(inc_->accepted);
    res.nodes = nodes_;
    res.ticks = ticks_;
    res.timed_out = timed_out_;
    return res;
  }

  /// Takes over a worker's result: its incumbents in the order found, its counts, its time-out.
  void take(const Result& res) {
    for (const Solution& found : res.accepted) insert(found.M, found.objective);
    nodes_ += res.nodes;
    ticks_ += res.ticks;
    timed_out_ = timed_out_ || res.timed_out;
  }
};

SolverOutput solve_exact(const Eigen::MatrixXd& G, const Eigen::MatrixXd& C, const MatrixXl& K, const MatrixXl& T,
                         const MatchingOptions& options) {
  Solver solver(G, C, K, T, options);
  return solver.run();
}

}  // namespace homap::matching_detail
