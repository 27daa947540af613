#include "matching/progress.h"

#include <chrono>
#include <system_error>
#include <utility>

namespace homap::matching_detail {

Heartbeat::Heartbeat(bool enabled, std::function<void()> beat) {
  if (!enabled) return;
  try {
    thread_ = std::thread([this, beat = std::move(beat)] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stopped_.wait_for(lock, std::chrono::milliseconds(500), [this] { return done_; })) beat();
    });
  } catch (const std::system_error&) {
  }
}

Heartbeat::~Heartbeat() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  stopped_.notify_all();
  thread_.join();
}

}  // namespace homap::matching_detail
