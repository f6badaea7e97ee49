// Evaluating a bound script allocates nothing once its string buffers have grown: checked by
// counting calls of the global operator new (replaced in this test binary).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <string>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/script.hpp"

namespace {
bool g_counting = false;
std::size_t g_allocations = 0;
}  // namespace

// Not inlined: GCC would otherwise pair the malloc/free inside with new/delete at the call
// sites and warn (-Wmismatched-new-delete) about a mismatch that is not there.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace bt = linecrew::bt;

TEST(ScriptAllocation, HotPathEvaluationDoesNotAllocate) {
  auto bb = bt::Blackboard::create();
  auto enums = std::make_shared<bt::ScriptingEnums>(bt::ScriptingEnums{{"RED", 1}});
  bb->set("battery", 73.5);
  bb->set("mode", std::string("inspect"));
  bb->set("count", 0);
  bb->set("label", std::string("uav"));
  const char* codes[] = {
      "battery > 20 && mode == 'inspect'",
      "count += 1; flag := count > 0 || battery >= 50",
      "label := mode .. '-' .. count; label != ''",
      "x := battery * 2 - 3 / 4; y := x > 100 ? 'high' : 'low'; color := RED",
      "mode == 'inspect' ? count + 1 : -1",
  };
  std::vector<bt::Script> scripts;
  for (const char* code : codes) scripts.push_back(bt::Script::compile(code, bb, enums));
  for (int warm = 0; warm < 3; ++warm) {
    for (auto& s : scripts) s.evaluate();
  }
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 1000; ++i) {
    for (auto& s : scripts) s.evaluate();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0U);
  // The counter itself works: building a long string while counting is seen.
  g_counting = true;
  const std::string probe(100, 'x');
  g_counting = false;
  EXPECT_GE(g_allocations, 1U) << probe.size();
  EXPECT_EQ(bb->get<int>("count"), 1003);
  EXPECT_EQ(bb->get<std::string>("label"), "inspect-1003");
}
