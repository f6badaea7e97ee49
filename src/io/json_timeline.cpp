// Plans with their derived timeline, for people and pictures. Kept apart from json_plan.cpp
// so that programs reading plans do not pull in the plan-checking layer.
#include "linecrew/check/timeline.hpp"
#include "linecrew/io/json.hpp"

namespace linecrew::io {

nlohmann::json to_json_with_timeline(const model::Problem& problem, const model::Plan& plan) {
  nlohmann::json j = to_json(plan);
  const std::vector<check::UavTimeline> timelines = check::derive_timeline(problem, plan);
  // derive_timeline returns one timeline per UAV plan, in plan order, one timing per step.
  for (std::size_t u = 0; u < timelines.size() && u < plan.uavs.size(); ++u) {
    auto& steps = j["uavs"][u]["steps"];
    for (std::size_t k = 0; k < timelines[u].steps.size() && k < steps.size(); ++k) {
      const check::StepTiming& t = timelines[u].steps[k];
      steps[k]["timeline"] = {{"arrival", t.arrival},
                              {"hover", t.hover},
                              {"travel_time", t.travel_time},
                              {"travel_distance", t.travel_distance},
                              {"charge_at_arrival", t.charge_at_arrival},
                              {"charge_at_start", t.charge_at_start},
                              {"charge_at_end", t.charge_at_end}};
    }
  }
  return j;
}

}  // namespace linecrew::io
