// Event timelines from and to JSON, through io's strict pointer-tracking reader.
#include "linecrew/sim/events_json.hpp"

#include <array>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"
#include "linecrew/io/limits.hpp"
#include "linecrew/model/lowering.hpp"

namespace linecrew::sim {
namespace {
using io::JsonCursor;
using nlohmann::json;

constexpr std::array<EventKind, 9> kKinds = {
    EventKind::new_action,   EventKind::update_action, EventKind::cancel_action,
    EventKind::battery_drop, EventKind::drain_factor,  EventKind::comm_dropout,
    EventKind::uav_failure,  EventKind::task_failure,  EventKind::worker_move};

EventKind parse_kind(const JsonCursor& c) {
  const std::string text = c.as_string();
  for (EventKind kind : kKinds)
    if (to_string(kind) == text) return kind;
  std::string allowed;
  for (EventKind kind : kKinds)
    allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(kind));
  c.fail("unknown event kind \"" + text + "\" (allowed: " + allowed + ")");
}

Event parse_event(const JsonCursor& c) {
  c.expect_object();
  Event event;
  event.time = c.at("time").number_in(0.0, io::limits::kMaxTime);
  switch (parse_kind(c.at("kind"))) {
    case EventKind::new_action:
      event.body =
          NewAction{io::action_from_json(c.at("action").value(), c.at("action").pointer())};
      break;
    case EventKind::update_action:
      event.body =
          UpdateAction{io::action_from_json(c.at("action").value(), c.at("action").pointer())};
      break;
    case EventKind::cancel_action:
      event.body = CancelAction{c.at("action").as_id()};
      break;
    case EventKind::battery_drop:
      event.body =
          BatteryDrop{c.at("uav").as_id(), c.at("amount").positive(io::limits::kMaxEnergy)};
      break;
    case EventKind::drain_factor:
      event.body =
          DrainFactor{c.at("uav").as_id(), c.at("factor").positive(io::limits::kMaxDrainFactor)};
      break;
    case EventKind::comm_dropout: {
      CommDropout dropout{c.at("uav").as_id(), c.at("until").number_in(0.0, io::limits::kMaxTime)};
      if (dropout.until < event.time) c.at("until").fail("must not be before time");
      event.body = dropout;
      break;
    }
    case EventKind::uav_failure:
      event.body = UavFailure{c.at("uav").as_id()};
      break;
    case EventKind::task_failure: {
      TaskFailure failure;
      failure.uav = c.at("uav").as_id();
      failure.task = c.optional<std::string>("task", "");
      failure.reason = c.optional<std::string>("reason", failure.reason);
      event.body = failure;
      break;
    }
    case EventKind::worker_move: {
      WorkerMove move;
      move.worker = c.at("worker").as_id();
      const JsonCursor path = c.at("path");
      for (const auto& point : path.items()) move.path.push_back(point.position());
      if (move.path.empty()) path.fail("must not be empty");
      if (const auto speed = c.find("speed"))
        move.speed = speed->positive(io::limits::kMinSpeed, io::limits::kMaxSpeed);
      event.body = move;
      break;
    }
  }
  c.finish();
  return event;
}

json vec3_json(const model::Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

}  // namespace

EventTimeline events_from_json(const nlohmann::json& value) {
  const JsonCursor root(value);
  root.expect_object();
  EventTimeline timeline;
  for (const auto& item : root.array("events")) timeline.events.push_back(parse_event(item));
  root.finish();
  timeline.sort();
  return timeline;
}

nlohmann::json to_json(const EventTimeline& timeline) {
  json events = json::array();
  for (const auto& event : timeline.events) {
    json j = {{"time", event.time}, {"kind", std::string(to_string(event.kind()))}};
    std::visit(
        [&j](const auto& body) {
          using T = std::decay_t<decltype(body)>;
          if constexpr (std::is_same_v<T, NewAction> || std::is_same_v<T, UpdateAction>) {
            j["action"] = io::to_json(body.action);
          } else if constexpr (std::is_same_v<T, CancelAction>) {
            j["action"] = body.action;
          } else if constexpr (std::is_same_v<T, BatteryDrop>) {
            j["uav"] = body.uav;
            j["amount"] = body.amount;
          } else if constexpr (std::is_same_v<T, DrainFactor>) {
            j["uav"] = body.uav;
            j["factor"] = body.factor;
          } else if constexpr (std::is_same_v<T, CommDropout>) {
            j["uav"] = body.uav;
            j["until"] = body.until;
          } else if constexpr (std::is_same_v<T, UavFailure>) {
            j["uav"] = body.uav;
          } else if constexpr (std::is_same_v<T, TaskFailure>) {
            j["uav"] = body.uav;
            if (!body.task.empty()) j["task"] = body.task;
            j["reason"] = body.reason;
          } else if constexpr (std::is_same_v<T, WorkerMove>) {
            j["worker"] = body.worker;
            json path = json::array();
            for (const auto& p : body.path) path.push_back(vec3_json(p));
            j["path"] = path;
            j["speed"] = body.speed;
          }
        },
        event.body);
    events.push_back(std::move(j));
  }
  return json{{"events", events}};
}

EventTimeline load_events(const std::filesystem::path& path) {
  return events_from_json(io::read_json_file(path));
}

EventTimeline load_events(const std::filesystem::path& path, const model::Scenario& scenario) {
  return events_from_json(io::read_json_file(path), scenario);
}

EventTimeline events_from_json(const nlohmann::json& value, const model::Scenario& scenario) {
  const JsonCursor root(value);
  root.expect_object();
  EventTimeline timeline;
  for (const auto& item : root.array("events")) timeline.events.push_back(parse_event(item));
  root.finish();
  check_event_references(scenario, timeline);  // file order: pointers match the file
  timeline.sort();
  return timeline;
}

void check_event_references(const model::Scenario& scenario, const EventTimeline& timeline) {
  // When each action id becomes known: scenario actions from the start, added ones at their
  // event's time; and every task id a task_failure may name.
  std::map<std::string, double> action_known;
  std::set<std::string> tasks;
  for (const auto& action : scenario.actions) action_known.emplace(action.id, -1.0);
  for (const auto& task : model::lower_tasks(scenario)) tasks.insert(task.id);
  for (std::size_t i = 0; i < timeline.events.size(); ++i) {
    const Event& event = timeline.events[i];
    if (const auto* added = std::get_if<NewAction>(&event.body)) {
      io::check_action_references(scenario.world, added->action,
                                  "/events/" + std::to_string(i) + "/action");
      const std::string at = "/events/" + std::to_string(i) + "/action/id";
      const auto [it, inserted] = action_known.emplace(added->action.id, event.time);
      if (!inserted) {
        throw io::InputError(at, "action \"" + added->action.id +
                                     "\" already exists (use update_action to change it)");
      }
      for (const auto& task : model::lower(added->action, scenario.world)) tasks.insert(task.id);
    } else if (const auto* updated = std::get_if<UpdateAction>(&event.body)) {
      io::check_action_references(scenario.world, updated->action,
                                  "/events/" + std::to_string(i) + "/action");
      for (const auto& task : model::lower(updated->action, scenario.world)) tasks.insert(task.id);
    }
  }
  for (std::size_t i = 0; i < timeline.events.size(); ++i) {
    const Event& event = timeline.events[i];
    const std::string at = "/events/" + std::to_string(i) + "/";
    auto uav = [&](const std::string& id) {
      if (!scenario.find_uav(id)) throw io::InputError(at + "uav", "unknown UAV \"" + id + "\"");
    };
    auto action = [&](const std::string& id, const std::string& pointer) {
      const auto it = action_known.find(id);
      if (it == action_known.end())
        throw io::InputError(at + pointer, "unknown action \"" + id + "\"");
      if (it->second > event.time) {
        std::ostringstream when;
        when << it->second;
        throw io::InputError(at + pointer, "action \"" + id + "\" is only added at t = " +
                                               when.str() + ", after this event");
      }
    };
    std::visit(
        [&](const auto& body) {
          using T = std::decay_t<decltype(body)>;
          if constexpr (std::is_same_v<T, UpdateAction>) {
            action(body.action.id, "action/id");
          } else if constexpr (std::is_same_v<T, CancelAction>) {
            action(body.action, "action");
          } else if constexpr (std::is_same_v<T, BatteryDrop> || std::is_same_v<T, DrainFactor> ||
                               std::is_same_v<T, CommDropout> || std::is_same_v<T, UavFailure>) {
            uav(body.uav);
          } else if constexpr (std::is_same_v<T, TaskFailure>) {
            uav(body.uav);
            if (!body.task.empty() && !tasks.count(body.task))
              throw io::InputError(at + "task", "unknown task \"" + body.task + "\"");
          } else if constexpr (std::is_same_v<T, WorkerMove>) {
            if (!scenario.world.find_worker(body.worker))
              throw io::InputError(at + "worker", "unknown worker \"" + body.worker + "\"");
          }
        },
        event.body);
  }
}

}  // namespace linecrew::sim
