#pragma once
// Helpers for scripted multi-tick scenarios.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "linecrew/bt/dry_run.hpp"

namespace bt_test {

/// Expected outcome of one root tick: root status and leaf events ("A:start:RUNNING", "B:halt").
struct Step {
  std::string root;
  std::vector<std::string> events;
};

inline std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

/// A dry run of `body` (the main tree's root node) with a JSON script.
inline std::unique_ptr<linecrew::bt::DryRun> make_run(
    const std::string& body, const std::string& script,
    linecrew::bt::Factory factory = linecrew::bt::Factory{}) {
  auto run = std::make_unique<linecrew::bt::DryRun>(std::move(factory),
                                                    linecrew::bt::DryRunScript::parse(script));
  run->load_text(wrap(body));
  return run;
}

/// A dry run of a whole XML document (several trees, models, ...).
inline std::unique_ptr<linecrew::bt::DryRun> make_run_doc(
    const std::string& xml, const std::string& script,
    linecrew::bt::Factory factory = linecrew::bt::Factory{}) {
  auto run = std::make_unique<linecrew::bt::DryRun>(std::move(factory),
                                                    linecrew::bt::DryRunScript::parse(script));
  run->load_text(xml);
  return run;
}

/// Ticks once per step and compares root status and events.
inline void expect_steps(linecrew::bt::DryRun& run, const std::vector<Step>& steps) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const linecrew::bt::TickRecord r = run.tick();
    EXPECT_EQ(std::string(linecrew::bt::to_string(r.root)), steps[i].root) << "tick " << i + 1;
    EXPECT_EQ(r.event_strings(), steps[i].events) << "tick " << i + 1;
  }
}

}  // namespace bt_test
