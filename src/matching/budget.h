#pragma once
// Time and effort of one solve: the one owner of the clock, the effort count (nodes plus clock checks), the
// limits, the stop shared by all threads of a solve, the runner-up's time window and the schedule of the
// heuristics pauses. Effort is deterministic, the clock is not: everything that must be reproducible
// (pauses, the projected search's cap, the first dive's cut) is decided by effort.
#include <atomic>
#include <chrono>
#include <climits>
#include <limits>
#include <memory>
#include <optional>

namespace homap::matching_detail {

class Budget {
 public:
  /// What a poll checks besides the runner-up window; the solver derives it from what it is searching.
  struct Limits {
    bool clock = true;                     // the time limit and the other threads' stop (off: a dive that must finish)
    std::optional<long long> dive_effort;  // the first dive on C is cut at this effort
  };

  Budget(double time_limit, double runner_up_time_limit);

  /// A budget for a worker thread: the same clock, limits and shared stop; no effort limit (the committing
  /// solver checks it, at commits) and no pauses.
  Budget for_worker() const;

  // ---- the clock (reads only) ---------------------------------------------------------------------------
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  double time_limit() const { return time_limit_; }

  // ---- effort -------------------------------------------------------------------------------------------
  void count_node() { ++nodes_; }
  long long nodes() const { return nodes_; }
  long long ticks() const { return ticks_; }
  long long effort() const;  // nodes + ticks / kTicksPerNode
  void add_counts(long long nodes, long long ticks) { nodes_ += nodes, ticks_ += ticks; }
  void reset_counts() { nodes_ = ticks_ = 0; }
  /// Stop (like a time-out) once the effort reaches `limit`; later results are then dropped (effort_stopped).
  void limit_effort(long long limit) { effort_limit_ = limit; }
  /// Every poll stores the effort there (a heuristics pause's progress, read by the committing thread).
  void publish_effort_to(std::atomic<long long>* out) { effort_out_ = out; }

  // ---- the stop -----------------------------------------------------------------------------------------
  /// The one clock check: counts it as effort and latches the stop once a limit is reached (then the other
  /// threads stop at their next poll). Nothing else happens here. A stopped budget does not count.
  void poll(const Limits& limits);
  bool stopped() const { return stopped_; }
  bool effort_stopped() const { return effort_stopped_; }  // the effort limit was reached
  bool dive_cut() const { return dive_cut_; }              // the first dive on C ran out of its effort
  /// Clears the stop, here and for the other threads (the first dive was cut, the search goes on).
  void resume();
  /// Sets this thread's stop alone (a worker's time-out taken over at a commit).
  void mark_stopped(bool stopped) { stopped_ = stopped; }
  /// Whether another thread of this solve has stopped.
  bool others_stopped() const { return stop_->load(std::memory_order_relaxed); }
  /// Stops every thread of this solve (a worker failed).
  void stop_all() { *stop_ = true; }

  // ---- the runner-up window -----------------------------------------------------------------------------
  /// The optimum is proven now: the runner-up gets runner_up_time_limit from here.
  void prove_optimum() { proven_at_ = elapsed(); }
  bool optimum_proven() const { return proven_at_.has_value(); }
  double proven_at() const { return *proven_at_; }

  // ---- heuristics pauses --------------------------------------------------------------------------------
  /// The first pause of a hard instance: after kPauseNodes of effort or a quarter of the remaining time.
  void schedule_first_pause();
  /// Whether the search should pause for heuristics now (never once stopped or proven).
  bool pause_due() const;
  /// No further pause until one is scheduled; true for the first pause.
  bool start_pause();
  /// After the first pause: the second, after 10x its effort or at half the time limit.
  void schedule_second_pause(bool first);

  // ---- enumeration rate ---------------------------------------------------------------------------------
  void record_enumeration(double seconds, long long visits) { enum_seconds_ += seconds, enum_visits_ += visits; }
  /// Enumeration visits (with their sorting) that fit in the remaining time at the rate seen so far, so an
  /// enumeration finished just before the deadline is not followed by a long sort past it.
  long long affordable_visits() const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double time_limit_, runner_up_time_limit_;
  std::optional<double> proven_at_;
  long long nodes_ = 0, ticks_ = 0;
  long long effort_limit_ = LLONG_MAX;
  std::atomic<long long>* effort_out_ = nullptr;
  bool stopped_ = false, effort_stopped_ = false, dive_cut_ = false;
  std::shared_ptr<std::atomic<bool>> stop_ = std::make_shared<std::atomic<bool>>(false);  // all threads
  double pause_at_ = std::numeric_limits<double>::infinity();  // seconds
  long long pause_effort_ = LLONG_MAX;
  int pauses_ = 0;
  double enum_seconds_ = 0;    // time spent in completed enumerations (with sorting)
  long long enum_visits_ = 0;  // their visits
};

}  // namespace homap::matching_detail
