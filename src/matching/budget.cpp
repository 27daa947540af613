#include "matching/budget.h"

#include <algorithm>

#include "matching/tuning.h"

namespace homap::matching_detail {

Budget::Budget(double time_limit, double runner_up_time_limit)
    : time_limit_(time_limit), runner_up_time_limit_(runner_up_time_limit) {}

Budget Budget::for_worker() const {
  Budget worker = *this;
  worker.effort_limit_ = LLONG_MAX;
  worker.effort_out_ = nullptr;
  worker.pause_at_ = std::numeric_limits<double>::infinity();
  worker.pause_effort_ = LLONG_MAX;
  return worker;
}

long long Budget::effort() const { return nodes_ + ticks_ / kTicksPerNode; }

void Budget::poll(const Limits& limits) {
  if (stopped_) return;
  const double t = elapsed();
  if (limits.clock && t > time_limit_) stopped_ = true;
  if (proven_at_ && t > *proven_at_ + runner_up_time_limit_) stopped_ = true;
  if (limits.clock && stop_->load(std::memory_order_relaxed)) stopped_ = true;
  if (effort() >= effort_limit_) stopped_ = effort_stopped_ = true;
  if (limits.dive_effort && effort() >= *limits.dive_effort) stopped_ = dive_cut_ = true;
  if (stopped_) *stop_ = true;
  ++ticks_;
  if (effort_out_) effort_out_->store(effort(), std::memory_order_relaxed);
}

void Budget::resume() {
  stopped_ = false;
  *stop_ = false;
}

void Budget::schedule_first_pause() {
  pause_effort_ = effort() + kPauseNodes;
  pause_at_ = elapsed() + 0.25 * std::max(0.0, time_limit_ - elapsed());
}

bool Budget::pause_due() const {
  return !stopped_ && !optimum_proven() && (elapsed() > pause_at_ || effort() >= pause_effort_);
}

bool Budget::start_pause() {
  pause_at_ = std::numeric_limits<double>::infinity();
  pause_effort_ = LLONG_MAX;
  return pauses_++ == 0;
}

void Budget::schedule_second_pause(bool first) {
  if (!first) return;
  pause_effort_ = effort() + 10 * kPauseNodes;
  pause_at_ = std::max(0.5 * time_limit_, elapsed());
}

long long Budget::affordable_visits() const {
  if (enum_visits_ < kBaseCap || !(enum_seconds_ > 0)) return LLONG_MAX;
  double deadline = std::min(time_limit_, pause_at_);
  if (proven_at_) deadline = std::min(deadline, *proven_at_ + runner_up_time_limit_);
  const double remaining = std::max(0.0, deadline - elapsed());
  const double affordable = static_cast<double>(enum_visits_) / enum_seconds_ * remaining;
  return affordable > 1e15 ? LLONG_MAX : std::max(kBaseCap, static_cast<long long>(affordable));
}

}  // namespace homap::matching_detail
