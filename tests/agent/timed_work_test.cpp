// The re-timing rule of timed work commands both executors use.
#include <gtest/gtest.h>

#include "linecrew/agent/timed_work.hpp"

namespace linecrew::agent {
namespace {

TEST(TimedWork, EndsWhenTheWorkLeftIsDoneAndMovesOnlyBeyondTheTolerance) {
  const TimedWork work = timed_work(10.0, 30.0, 12.0);
  EXPECT_DOUBLE_EQ(work.left, 18.0);
  EXPECT_DOUBLE_EQ(work.end, 28.0);
  EXPECT_FALSE(work.moved_from(28.0 + 5e-7));  // the same end, seen on another tick
  EXPECT_TRUE(work.moved_from(28.0 + 2e-6));   // a new queue asked for other work
  EXPECT_TRUE(work.moved_from(40.0));
}

TEST(TimedWork, OverdoneWorkEndedInThePast) {
  const TimedWork work = timed_work(10.0, 5.0, 6.0);
  EXPECT_DOUBLE_EQ(work.left, -1.0);
  EXPECT_DOUBLE_EQ(work.end, 9.0);
}

}  // namespace
}  // namespace linecrew::agent
