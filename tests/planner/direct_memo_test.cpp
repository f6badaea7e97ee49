// The greedy engine's memo (src/planner/greedy/direct_memo.hpp): what it returns is only ever
// the value put for the very key asked, whatever it evicted; reset forgets everything, also
// when its stamp wraps.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>

#include "../../src/planner/greedy/direct_memo.hpp"

namespace linecrew::planner {
namespace {

using Memo = greedy::DirectMemo<std::uint64_t, int>;

TEST(DirectMemo, FindsOnlyWhatWasPutForThatKeyAtThatIndex) {
  Memo memo;
  EXPECT_EQ(memo.size(), 0U);
  memo.reset(4);
  EXPECT_EQ(memo.find(0, 7), nullptr);
  EXPECT_EQ(memo.put(0, 7, 70), 70);
  ASSERT_NE(memo.find(0, 7), nullptr);
  EXPECT_EQ(*memo.find(0, 7), 70);
  EXPECT_EQ(memo.find(1, 7), nullptr);  // another index is another table
  EXPECT_EQ(memo.find(0, 8), nullptr);
}

TEST(DirectMemo, TwoWaysThenTheLeastRecentlyUsedGoes) {
  Memo memo;
  memo.reset(1);
  memo.put(0, 1, 10);
  memo.put(0, 2, 20);
  ASSERT_NE(memo.find(0, 1), nullptr);  // 1 is now the more recent one
  memo.put(0, 3, 30);                   // evicts 2
  EXPECT_EQ(memo.find(0, 2), nullptr);
  ASSERT_NE(memo.find(0, 1), nullptr);
  EXPECT_EQ(*memo.find(0, 1), 10);
  ASSERT_NE(memo.find(0, 3), nullptr);
  EXPECT_EQ(*memo.find(0, 3), 30);
}

TEST(DirectMemo, ResetForgetsEveryKeyAndGrowsOnly) {
  Memo memo;
  memo.reset(8);
  for (std::uint64_t k = 0; k < 8; ++k) memo.put(static_cast<std::size_t>(k), k, 1);
  memo.reset(2);
  EXPECT_EQ(memo.size(), 2U);
  for (std::uint64_t k = 0; k < 2; ++k)
    EXPECT_EQ(memo.find(static_cast<std::size_t>(k), k), nullptr);
  memo.reset(8);
  for (std::uint64_t k = 0; k < 8; ++k)
    EXPECT_EQ(memo.find(static_cast<std::size_t>(k), k), nullptr);
}

TEST(DirectMemo, StampWrapForgetsOldEntries) {
  // When the stamp wraps, an entry put under the stamp it starts again from must not come back.
  // An 8-bit stamp wraps after 255 resets (the engine's 32-bit one after 2^32 - 1).
  greedy::DirectMemo<std::uint64_t, int, std::uint8_t> memo;
  memo.reset(2);  // stamp 2
  memo.put(0, 5, 50);
  memo.reset(2);  // 3
  memo.put(1, 6, 60);
  for (int i = 0; i < 253; ++i) memo.reset(2);  // 256 wraps to 0: wiped, stamp 1
  for (int i = 0; i < 2; ++i) memo.reset(2);    // 2 and 3 again
  EXPECT_EQ(memo.find(0, 5), nullptr);
  EXPECT_EQ(memo.find(1, 6), nullptr);
  memo.put(0, 7, 70);
  ASSERT_NE(memo.find(0, 7), nullptr);
  EXPECT_EQ(*memo.find(0, 7), 70);
}

TEST(DirectMemo, AgreesWithAMapOfEverythingPutOnARandomSequence) {
  // Whatever it returns equals the last value put for that (index, key); misses are allowed.
  Memo memo;
  std::map<std::pair<std::size_t, std::uint64_t>, int> last;
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  memo.reset(16);
  int hits = 0;
  for (int step = 0; step < 20000; ++step) {
    const std::size_t index = next() % 16;
    const std::uint64_t key = next() % 5;
    if (next() % 3 == 0) {
      const int value = static_cast<int>(next() % 1000);
      memo.put(index, key, value);
      last[{index, key}] = value;
    } else if (const int* found = memo.find(index, key)) {
      ASSERT_TRUE(last.count({index, key}));
      EXPECT_EQ(*found, (last[{index, key}]));
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace linecrew::planner
