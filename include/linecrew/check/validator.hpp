#pragma once
/// \file The plan validator: the single source of truth for "feasible".

#include <string>
#include <string_view>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::check {

/// The feasibility rules of the design note, one value per rule.
enum class Rule {
  reference,     ///< plan names an unknown UAV, task, station or tool, or a UAV twice
  availability,  ///< a UAV marked unavailable in the fleet state has steps
  capability,    ///< UAV lacks the task's capability
  crew_size,     ///< a slot index outside the crew, or a hard crew not filled
  coverage,      ///< fragments do not add up to the task's remaining duration / overlap / missing
  split,         ///< a cut in a task whose policy forbids it, or a fragment shorter than allowed
  relay_continuity,  ///< relay fragments not back to back / crew members not synchronised
  timing,            ///< start before arrival, end inconsistent with the step, before task arrival
  overlap,           ///< a step starts before the previous one ended
  battery,           ///< charge below reserve at some instant
  tool,              ///< missing / wrong tool, pick while carrying, drop of a tool not carried
  unassignable,      ///< a listed unassignable task that is also planned, or a claim that is false
};

std::string_view to_string(Rule rule);

/// One broken rule, located.
struct Violation {
  Rule rule = Rule::reference;
  std::string uav;   ///< empty when not tied to a UAV
  int step = -1;     ///< index in that UAV's steps, or -1
  std::string task;  ///< empty when not tied to a task
  std::string message;
  bool operator==(const Violation&) const = default;
};

/// Every violation of `plan` against `problem` (empty: feasible). Never stops at the first.
std::vector<Violation> validate(
    const model::Problem& problem, const model::Plan& plan,
    const battery::BatteryModel& battery = battery::default_battery_model());

/// Convenience: true when validate() finds nothing.
bool is_feasible(const model::Problem& problem, const model::Plan& plan,
                 const battery::BatteryModel& battery = battery::default_battery_model());

/// "uav U1 step 3 (task a/wp0): battery: charge 4.2 below reserve 5 at arrival"
std::string describe(const Violation& violation);

}  // namespace linecrew::check
