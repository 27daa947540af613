// The root's subtrees on threads (search.h), searched so that the result depends neither on timing nor on the
// number of threads: results are committed in subtree order, and each subtree starts from the incumbents
// committed a fixed number of subtrees earlier. Heuristics pauses run beside the workers and enter at a commit
// fixed by effort.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "matching/search.h"
#include "matching/tuning.h"

namespace homap::matching_detail {

struct Solver::Result {  // of a root subtree or a heuristics pause searched by a worker copy
  std::vector<Solution> accepted;
  long long nodes = 0, ticks = 0;
  bool timed_out = false, done = false;
  std::exception_ptr error;
};

/// Runs task(solver, k) for the root's subtrees k = 0, …, count − 1 on threads_ threads, reproducibly:
/// subtree k starts from the incumbents as they were once subtrees 0, …, k − kSubtreeWindow − 1 were
/// committed (in order, each with the incumbents it found), so its search depends neither on timing nor on
/// the number of threads. A heuristics pause starts at a commit, from the incumbents then, on its own thread
/// beside the workers, and its incumbents enter at the first commit max(kHeuristicsLag, kHeuristicsLagFactor ×
/// its own effort) later (or at the end). Past the time limit the remaining subtrees are skipped. After an
/// exception in subtree k, later subtrees are not committed and it is rethrown.
void Solver::search_subtrees(size_t count, const std::function<void(Solver&, size_t)>& task) {
  if (count == 0) return;
  std::vector<Result> results(count);
  std::vector<std::pair<size_t, Snapshot>> snapshots{{0, inc_->snapshot()}};  // (commits, incumbents) on change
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
    budget_.schedule_second_pause(pause->first);
    pause.reset();
  };
  const Role role = role_;
  role_ = Role::Committer;

  // Commits finished subtrees in order; the caller holds `lock`, released while a commit runs.
  auto advance = [&](std::unique_lock<std::mutex>& lock) {
    if (committing) return;  // the committing thread picks this result up
    committing = true;
    while (committed < count && results[committed].done && !failure && !budget_.effort_stopped()) {
      Result& res = results[committed];
      lock.unlock();
      take(res);
      progress_->committed_nodes.store(budget_.nodes(), std::memory_order_relaxed);
      checkpoint();  // the main solver's clock and progress report
      // A pause's incumbents enter at the first commit with effort >= launch + max(lag, factor · its own
      // effort E): reproducible, and the search rarely waits for it. While it runs, E so far bounds the merge
      // point from below; only when the search gets there first does the committer wait.
      while (pause) {
        const bool finished = pause->finished.load(std::memory_order_acquire);
        const long long e = pause->effort.load(std::memory_order_relaxed);
        if (budget_.effort() < pause->launched + std::max(kHeuristicsLag, kHeuristicsLagFactor * e)) break;
        if (finished) {
          merge_pause();
          break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      if (!pause && budget_.pause_due()) {  // from the incumbents as committed so far
        pause.emplace();
        pause->first = budget_.start_pause();
        pause->launched = budget_.effort();
        pause->solver = worker_copy();
        Pause& p = *pause;
        p.solver->budget_.publish_effort_to(&p.effort);
        auto heuristics = [&p] {
          p.solver->run_heuristics(p.first);
          p.effort = p.solver->budget_.effort();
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
      Snapshot state = inc_->snapshot();
      lock.lock();
      if (res.error) failure = res.error;
      ++committed;
      if (!same(state, snapshots.back().second)) snapshots.emplace_back(committed, std::move(state));
      committed_more.notify_all();
    }
    committing = false;
  };
  std::function<void()> more_threads;  // starts the helper threads once the subtrees prove long enough
  auto loop = [&](Solver& worker, bool calling_thread) {
    // Past the time limit the remaining subtrees are skipped (a last level can have 10⁵ of them).
    for (size_t k; !budget_.others_stopped() && (k = next.fetch_add(1)) < count;) {
      if (calling_thread) more_threads();
      std::unique_lock<std::mutex> lock(mutex);
      const size_t base = k > kSubtreeWindow ? k - kSubtreeWindow : 0;
      committed_more.wait(lock, [&] { return committed >= base || failure || budget_.others_stopped(); });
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
  workers.push_back(worker_copy());
  progress_->committed_nodes.store(budget_.nodes(), std::memory_order_relaxed);
  std::optional<Heartbeat> heartbeat;  // until the subtrees are done (it reads only atomics and lower_)
  std::vector<std::thread> pool;
  std::exception_ptr crash;  // not from a subtree (allocation failure while committing)
  std::mutex crash_mutex;
  auto guarded = [&](Solver& worker, bool calling_thread) {
    try {
      loop(worker, calling_thread);
    } catch (...) {  // the commits may have stopped with it: wake every waiting worker
      {
        std::lock_guard<std::mutex> lock(crash_mutex);
        if (!crash) crash = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        budget_.stop_all();
      }
      committed_more.notify_all();
    }
  };
  // The calling thread starts alone; the helpers and the heartbeat start only once the subtrees have run
  // kSerialSubtreeSeconds, so that small instances (most of them) do not pay for starting and joining threads.
  // Which thread searches a subtree changes nothing in the result (see above).
  const double serial_until = budget_.elapsed() + kSerialSubtreeSeconds;
  bool started = false;
  more_threads = [&] {
    if (started || budget_.elapsed() < serial_until) return;
    started = true;
    for (int t = 1; t < threads; ++t) workers.push_back(worker_copy());
    heartbeat.emplace(static_cast<bool>(opt_.progress), [this] {
      report_progress(false, progress_->committed_nodes.load(std::memory_order_relaxed));
    });
    for (int t = 1; t < threads; ++t) try {
        pool.emplace_back(guarded, std::ref(*workers[size_t(t)]), false);
      } catch (const std::system_error&) {  // the system gives no more threads: the started ones do the work
        break;
      }
  };
  workers[0]->on_checkpoint_ = [&more_threads] { more_threads(); };  // also during a long first subtree
  guarded(*workers[0], true);
  for (auto& thread : pool) thread.join();
  // Finished after a time-out, waiting for earlier ones (after an effort stop they are dropped: which
  // of them finished depends on timing).
  for (size_t k = committed; k < count && !failure && !budget_.effort_stopped(); ++k)
    if (results[k].done) take(results[k]);
  if (pause && budget_.effort_stopped()) {
    if (pause->thread.joinable()) pause->thread.join();
    pause.reset();
  }
  if (pause) merge_pause();  // a pause still running when the subtrees ran out
  role_ = role;
  if (crash) std::rethrow_exception(crash);
  if (failure) std::rethrow_exception(failure);
}

/// A copy for another thread: same problem, level and modes, the same budget's clock and shared stop, its own
/// incumbents (a copy of the current ones, logged) and counters; never pauses for heuristics itself.
std::unique_ptr<Solver> Solver::worker_copy() const {
  std::unique_ptr<Solver> w;
  {
    // Copying opt_ copies the progress callback's state, which a heartbeat's report may be changing.
    std::lock_guard<std::mutex> lock(progress_->mutex);
    w = std::make_unique<Solver>(*this);
  }
  w->role_ = Role::Worker;
  w->opt_.progress = nullptr;
  w->on_checkpoint_ = nullptr;
  w->budget_ = w->budget_.for_worker();
  w->restart_from(inc_->snapshot());
  return w;
}

/// Fresh logged incumbents holding `start`, zero counters.
void Solver::restart_from(const Snapshot& start) {
  inc_ = std::make_shared<Incumbents>();
  if (start.first) insert(start.first->M, start.first->objective);
  if (start.second) insert(start.second->M, start.second->objective);
  inc_->start_log();
  budget_.reset_counts();
}

/// What a worker copy found and counted since restart_from (its log is moved out).
Solver::Result Solver::harvest() {
  Result res;
  res.accepted = inc_->take_log();
  res.nodes = budget_.nodes();
  res.ticks = budget_.ticks();
  res.timed_out = budget_.stopped();
  return res;
}

/// Takes over a worker's result: its incumbents in the order found, its counts, its time-out.
void Solver::take(const Result& res) {
  for (const Solution& found : res.accepted) insert(found.M, found.objective);
  budget_.add_counts(res.nodes, res.ticks);
  budget_.mark_stopped(budget_.stopped() || res.timed_out);
}

}  // namespace homap::matching_detail
