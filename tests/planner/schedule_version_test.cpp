// The greedy engine's Schedule (src/planner/greedy/engine.hpp): its version names one content
// only. An edit always moves to a version never used before, prefix_unchanged is never true
// when an item before the asked size changed, and a schedule cut back to an earlier size after
// appends only is the earlier one again. (The engine restores the earlier version then, and
// with it the cached insertion bounds: a wrong "unchanged" would prune with stale bounds.)
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "../../src/planner/greedy/engine.hpp"

namespace linecrew::planner {
namespace {

using greedy::Item;
using greedy::Schedule;

std::vector<double> lengths(const Schedule& s) {
  std::vector<double> out;
  for (const Item& it : s) out.push_back(it.length);
  return out;
}

TEST(ScheduleVersion, AppendsKeepThePrefixAndAChangeBelowDoesNot) {
  Schedule s;
  Item it;
  for (int i = 0; i < 3; ++i) {
    it.length = i;
    s.edit_from(s.size()).push_back(it);
  }
  const std::uint64_t v = s.version();
  it.length = 10;
  s.edit_from(s.size()).push_back(it);
  s.edit_from(3).back().length = 11;  // the appended item only
  EXPECT_TRUE(s.prefix_unchanged(v, 3));
  EXPECT_FALSE(s.prefix_unchanged(v, 4));
  s.edit_from(3).resize(3);
  EXPECT_TRUE(s.prefix_unchanged(v, 3));
  s.edit_from(2).back().length = 12;  // below the size of version v
  EXPECT_FALSE(s.prefix_unchanged(v, 3));
  EXPECT_TRUE(s.prefix_unchanged(v, 2));
  EXPECT_FALSE(s.prefix_unchanged(v, 3));
  s.edit().clear();
  EXPECT_FALSE(s.prefix_unchanged(v, 1));
  EXPECT_TRUE(s.prefix_unchanged(s.version(), 0));
}

TEST(ScheduleVersion, RandomEditsNeverClaimAChangedPrefixAndNeverReuseAVersion) {
  std::mt19937 rng(7);
  for (int run = 0; run < 200; ++run) {
    Schedule s;
    struct Mark {
      std::uint64_t version;
      std::vector<double> items;
    };
    std::vector<Mark> marks;
    std::set<std::uint64_t> seen{s.version()};
    double next = 0.0;
    for (int step = 0; step < 60; ++step) {
      const std::size_t n = s.size();
      switch (rng() % 5) {
        case 0:
        case 1: {  // append one item
          Item it;
          it.length = ++next;
          s.edit_from(n).push_back(it);
          break;
        }
        case 2: {  // cut back to a random size
          const std::size_t to = n ? rng() % (n + 1) : 0;
          s.edit_from(to).resize(to);
          break;
        }
        case 3: {  // change one item, passing its index (or a lower one)
          if (!n) continue;
          const std::size_t i = rng() % n;
          const std::size_t from = i ? rng() % (i + 1) : 0;
          s.edit_from(from)[i].length = ++next;
          break;
        }
        default:
          marks.push_back({s.version(), lengths(s)});
          continue;
      }
      EXPECT_TRUE(seen.insert(s.version()).second) << "version " << s.version() << " reused";
      const std::vector<double> now = lengths(s);
      for (const Mark& m : marks) {
        const std::size_t size = m.items.size();
        if (now.size() < size || !s.prefix_unchanged(m.version, size)) continue;
        // Claimed unchanged: the first `size` items are those of the mark.
        for (std::size_t i = 0; i < size; ++i) ASSERT_EQ(now[i], m.items[i]) << "run " << run;
      }
      // Back to a mark whose items are the current ones: the version is that mark's again,
      // and the next edit still moves to a new one.
      for (const Mark& m : marks) {
        if (m.items == now && s.prefix_unchanged(m.version, now.size())) {
          s.restore(m.version);
          break;
        }
      }
    }
  }
}

}  // namespace
}  // namespace linecrew::planner
