// Tests of the solver's budget (src/matching/budget.h): effort counting, the stop latch and what sets it, the
// pause schedule. Decided by effort, not by the clock, wherever a test can.
#include <gtest/gtest.h>

#include <atomic>

#include "matching/budget.h"
#include "matching/tuning.h"

namespace homap::matching_detail {
namespace {

constexpr double kLong = 1e6;  // a time limit no test reaches

TEST(Budget, EffortIsNodesPlusChecksOverTicksPerNode) {
  Budget b(kLong, kLong);
  for (int i = 0; i < 3; ++i) b.count_node();
  for (long long i = 0; i < 2 * kTicksPerNode + 1; ++i) b.poll({});
  EXPECT_EQ(b.nodes(), 3);
  EXPECT_EQ(b.ticks(), 2 * kTicksPerNode + 1);
  EXPECT_EQ(b.effort(), 5);
  EXPECT_FALSE(b.stopped());
  b.add_counts(10, kTicksPerNode);
  EXPECT_EQ(b.effort(), 16);
  b.reset_counts();
  EXPECT_EQ(b.effort(), 0);
}

TEST(Budget, EffortLimitLatchesAndAStoppedBudgetStopsCounting) {
  Budget b(kLong, kLong);
  b.limit_effort(2);
  b.count_node();
  b.poll({});
  EXPECT_FALSE(b.stopped());
  b.count_node();
  b.poll({});  // effort 2 reached: latched, and this check still counts
  EXPECT_TRUE(b.stopped());
  EXPECT_TRUE(b.effort_stopped());
  EXPECT_FALSE(b.dive_cut());
  EXPECT_TRUE(b.others_stopped());  // the other threads of the solve see it
  const long long ticks = b.ticks();
  b.poll({});
  EXPECT_EQ(b.ticks(), ticks);
  // A worker's budget shares the stop but not the effort limit.
  Budget worker = b.for_worker();
  worker.resume();
  EXPECT_FALSE(b.others_stopped());
  for (int i = 0; i < 5; ++i) worker.count_node(), worker.poll({});
  EXPECT_FALSE(worker.stopped());
}

TEST(Budget, DiveCutOnlyWhereTheLimitsSaySoAndResumeClearsTheStop) {
  Budget b(kLong, kLong);
  Budget::Limits dive;
  dive.dive_effort = 1;
  b.poll({});
  EXPECT_FALSE(b.stopped());
  b.count_node();
  b.poll({});  // no dive limit in force
  EXPECT_FALSE(b.stopped());
  b.poll(dive);
  EXPECT_TRUE(b.stopped());
  EXPECT_TRUE(b.dive_cut());
  b.resume();
  EXPECT_FALSE(b.stopped());
  EXPECT_FALSE(b.others_stopped());
  EXPECT_TRUE(b.dive_cut());  // the fact stays: the projected target gets the larger share
}

TEST(Budget, TimeLimitAndSharedStopApplyUnlessTheClockIsOff) {
  Budget b(-1, kLong);  // already past its limit
  Budget::Limits no_clock;
  no_clock.clock = false;
  b.poll(no_clock);
  EXPECT_FALSE(b.stopped());
  b.poll({});
  EXPECT_TRUE(b.stopped());
  Budget other(kLong, kLong);
  Budget worker = other.for_worker();
  other.stop_all();
  worker.poll(no_clock);
  EXPECT_FALSE(worker.stopped());
  worker.poll({});
  EXPECT_TRUE(worker.stopped());
}

TEST(Budget, RunnerUpWindowStopsEvenWithoutTheClock) {
  Budget b(kLong, 0);
  EXPECT_FALSE(b.optimum_proven());
  b.poll({});
  EXPECT_FALSE(b.stopped());
  b.prove_optimum();
  EXPECT_TRUE(b.optimum_proven());
  Budget::Limits no_clock;
  no_clock.clock = false;
  while (b.elapsed() <= b.proven_at()) {
  }
  b.poll(no_clock);
  EXPECT_TRUE(b.stopped());
}

TEST(Budget, PausesAreScheduledByEffortOnceThenTenTimesLater) {
  Budget b(kLong, kLong);
  EXPECT_FALSE(b.pause_due());  // nothing scheduled
  b.schedule_first_pause();
  for (long long i = 0; i + 1 < kPauseNodes; ++i) b.count_node();
  EXPECT_FALSE(b.pause_due());
  b.count_node();
  EXPECT_TRUE(b.pause_due());
  EXPECT_FALSE(b.for_worker().pause_due());  // workers never pause
  EXPECT_TRUE(b.start_pause());
  EXPECT_FALSE(b.pause_due());
  b.schedule_second_pause(true);
  for (long long i = 0; i + 1 < 10 * kPauseNodes; ++i) b.count_node();
  EXPECT_FALSE(b.pause_due());
  b.count_node();
  EXPECT_TRUE(b.pause_due());
  EXPECT_FALSE(b.start_pause());  // the second
  b.schedule_second_pause(false);  // no third
  for (int i = 0; i < 100 * kPauseNodes; ++i) b.count_node();
  EXPECT_FALSE(b.pause_due());
}

TEST(Budget, PollPublishesTheEffort) {
  Budget b(kLong, kLong);
  std::atomic<long long> out{-1};
  b.publish_effort_to(&out);
  b.count_node();
  b.poll({});
  EXPECT_EQ(out.load(), 1);
  EXPECT_EQ(b.for_worker().effort(), 1);  // a worker starts from the same counts (the solver resets them)
}

}  // namespace
}  // namespace homap::matching_detail
