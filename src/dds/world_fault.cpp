// World faults for an agent node, as JSON lines (see world_fault.hpp).
#include "linecrew/dds/world_fault.hpp"

#include <limits>

#include "linecrew/io/json_reader.hpp"
#include "linecrew/model/lowering.hpp"

namespace linecrew::dds {
namespace {

nlohmann::json vec_json(const model::Vec3& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::vector<model::Vec3> points(const io::JsonCursor& c, std::string_view key) {
  std::vector<model::Vec3> out;
  for (const auto& item : c.array(key)) out.push_back(item.as_vec3());
  return out;
}

// The places where the slots of task `id` work, as the simulator arms a task failure; a task
// nobody knows gets a place that never matches.
std::vector<model::Vec3> task_places(const std::string& id, const model::Scenario& scenario,
                                     const std::vector<model::Action>& extra_actions) {
  std::vector<model::Action> actions = scenario.actions;
  actions.insert(actions.end(), extra_actions.begin(), extra_actions.end());
  for (const auto& action : actions) {
    for (const auto& task : model::lower(action, scenario.world)) {
      if (task.id != id) continue;
      std::vector<model::Vec3> places = task.viewpoints;
      if (places.empty()) places.push_back(task.position);
      return places;
    }
  }
  for (const auto& task : scenario.tasks) {
    if (task.id != id) continue;
    std::vector<model::Vec3> places = task.viewpoints;
    if (places.empty()) places.push_back(task.position);
    return places;
  }
  return {model::Vec3::Constant(std::numeric_limits<double>::quiet_NaN())};
}

}  // namespace

WorldFault world_fault_from_json(const nlohmann::json& json) {
  const io::JsonCursor c(json);
  c.expect_object();
  const std::string kind = c.at("kind").as_id();
  WorldFault fault;
  if (kind == "battery_drop") {
    fault = sim::BatteryDrop{"", c.at("amount").non_negative()};
  } else if (kind == "drain_factor") {
    fault = sim::DrainFactor{"", c.at("factor").positive()};
  } else if (kind == "uav_failure") {
    fault = sim::UavFailure{};
  } else if (kind == "task_failure") {
    fault = TaskCommandFailure{points(c, "places"),
                               c.optional<std::string>("reason", "controller failure")};
  } else if (kind == "comm_dropout") {
    fault = sim::CommDropout{"", c.at("until").as_number()};
  } else if (kind == "worker_move") {
    fault = sim::WorkerMove{c.at("worker").as_id(), points(c, "path"), c.at("speed").positive()};
  } else {
    c.at("kind").fail("unknown fault kind \"" + kind +
                      "\" (allowed: battery_drop, drain_factor, uav_failure, task_failure, "
                      "comm_dropout, worker_move)");
  }
  c.finish();
  return fault;
}

nlohmann::json to_json(const WorldFault& fault) {
  return std::visit(
      [](const auto& f) -> nlohmann::json {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, sim::BatteryDrop>) {
          return {{"kind", "battery_drop"}, {"amount", f.amount}};
        } else if constexpr (std::is_same_v<T, sim::DrainFactor>) {
          return {{"kind", "drain_factor"}, {"factor", f.factor}};
        } else if constexpr (std::is_same_v<T, sim::UavFailure>) {
          return {{"kind", "uav_failure"}};
        } else if constexpr (std::is_same_v<T, TaskCommandFailure>) {
          nlohmann::json places = nlohmann::json::array();
          for (const auto& p : f.places) places.push_back(vec_json(p));
          return {{"kind", "task_failure"}, {"places", places}, {"reason", f.reason}};
        } else if constexpr (std::is_same_v<T, sim::CommDropout>) {
          return {{"kind", "comm_dropout"}, {"until", f.until}};
        } else {
          nlohmann::json path = nlohmann::json::array();
          for (const auto& p : f.path) path.push_back(vec_json(p));
          return {
              {"kind", "worker_move"}, {"worker", f.worker}, {"path", path}, {"speed", f.speed}};
        }
      },
      fault);
}

std::optional<WorldFault> world_fault_for(const sim::Event& event, const std::string& uav,
                                          const model::Scenario& scenario,
                                          const std::vector<model::Action>& extra_actions) {
  return std::visit(
      [&](const auto& body) -> std::optional<WorldFault> {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, sim::WorkerMove>) {
          return body;
        } else if constexpr (std::is_same_v<T, sim::BatteryDrop> ||
                             std::is_same_v<T, sim::DrainFactor> ||
                             std::is_same_v<T, sim::UavFailure> ||
                             std::is_same_v<T, sim::CommDropout>) {
          if (body.uav != uav) return std::nullopt;
          return body;
        } else if constexpr (std::is_same_v<T, sim::TaskFailure>) {
          if (body.uav != uav) return std::nullopt;
          TaskCommandFailure failure;
          failure.reason = body.reason;
          if (!body.task.empty()) failure.places = task_places(body.task, scenario, extra_actions);
          return failure;
        } else {
          return std::nullopt;  // crew events travel as crew requests
        }
      },
      event.body);
}

}  // namespace linecrew::dds
