#pragma once
// Progress reports of a solve: from the thread that polls the budget, and while the root's subtrees run (where
// the main solver only polls at commits, seconds apart on hard levels) also from a heartbeat thread; one
// report at a time, node counts never decrease.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace homap::matching_detail {

struct ProgressState {
  std::mutex mutex;
  std::atomic<double> last{0};                 // time of the last report: written under mutex, read also without it
  long long last_nodes = 0;                    // under mutex: reported node counts never decrease
  std::atomic<long long> committed_nodes{0};  // nodes as of the last commit (the heartbeat's count)
};

/// While alive, calls beat() every 0.5 s from its own thread. Disabled, or without a thread to be had, it does
/// nothing.
class Heartbeat {
 public:
  Heartbeat(bool enabled, std::function<void()> beat);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable stopped_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace homap::matching_detail
