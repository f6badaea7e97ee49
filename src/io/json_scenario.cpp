// Scenario, action and task JSON (shape documented in docs/model.md, schema in
// schemas/scenario.schema.json). Reading is strict: every field is type- and range-checked,
// unknown fields are rejected and every reference must resolve, so planners can trust a
// loaded scenario without re-checking it.
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "json_enums.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"
#include "linecrew/io/limits.hpp"

namespace linecrew::io {

using detail::kActionKinds;
using detail::kMaxCrewSize;
using detail::kSplitPolicies;
using detail::kTaskKinds;
using detail::parse_enum;
using detail::vec3_json;
using nlohmann::json;

namespace {

// --- reading ---------------------------------------------------------------------------------

model::Station parse_station(const JsonCursor& c) {
  c.expect_object();
  model::Station s;
  s.id = c.at("id").as_id();
  s.position = c.at("position").position();
  c.finish();
  return s;
}

model::Worker parse_worker(const JsonCursor& c) {
  c.expect_object();
  model::Worker w;
  w.id = c.at("id").as_id();
  w.position = c.at("position").position();
  c.finish();
  return w;
}

model::World parse_world(const JsonCursor& c) {
  model::World world;
  IdRegistry stations, depots, workers, towers, tools;
  for (const auto& item : c.array("stations")) {
    world.stations.push_back(parse_station(item));
    stations.add(world.stations.back().id, item.pointer());
  }
  for (const auto& item : c.optional_array("depots")) {
    item.expect_object();
    model::ToolDepot d;
    d.id = item.at("id").as_id();
    d.position = item.at("position").position();
    for (const auto& tool : item.optional_array("tools")) {
      d.tools.push_back(tool.as_id());
      // Each tool type lives at exactly one depot: that is where planners send UAVs for it.
      if (const std::string* first = tools.where(d.tools.back())) {
        tool.fail("tool \"" + d.tools.back() + "\" is already kept at " + *first +
                  " (each tool is kept by at most one depot)");
      }
      tools.add(d.tools.back(), tool.pointer());
    }
    item.finish();
    depots.add(d.id, item.pointer());
    world.depots.push_back(std::move(d));
  }
  for (const auto& item : c.optional_array("workers")) {
    world.workers.push_back(parse_worker(item));
    workers.add(world.workers.back().id, item.pointer());
  }
  for (const auto& item : c.optional_array("towers")) {
    item.expect_object();
    model::Tower t;
    t.id = item.at("id").as_id();
    t.position = item.at("position").position();
    if (const auto h = item.find("height")) t.height = h->positive(limits::kMaxCoordinate);
    item.finish();
    towers.add(t.id, item.pointer());
    world.towers.push_back(std::move(t));
  }
  for (const auto& item : c.optional_array("wires")) {
    item.expect_object();
    model::Wire w;
    const JsonCursor from = item.at("from_tower");
    const JsonCursor to = item.at("to_tower");
    w.from_tower = from.as_id();
    w.to_tower = to.as_id();
    if (!towers.contains(w.from_tower)) from.fail("unknown tower \"" + w.from_tower + "\"");
    if (!towers.contains(w.to_tower)) to.fail("unknown tower \"" + w.to_tower + "\"");
    item.finish();
    world.wires.push_back(std::move(w));
  }
  c.finish();
  return world;
}

model::BatterySpec parse_battery(const JsonCursor& c) {
  c.expect_object();
  model::BatterySpec b;
  if (const auto v = c.find("capacity")) b.capacity = v->positive(limits::kMaxEnergy);
  if (const auto v = c.find("reserve")) {
    b.reserve = v->non_negative(limits::kMaxEnergy);
    if (!(b.reserve < b.capacity))
      v->fail("must be < capacity (" + format_number(b.capacity) + ")");
  } else if (!(b.reserve < b.capacity)) {
    c.fail("reserve (" + format_number(b.reserve) + ") must be < capacity");
  }
  if (const auto v = c.find("travel_rate")) b.travel_rate = v->non_negative(limits::kMaxRate);
  if (const auto v = c.find("hover_rate")) b.hover_rate = v->non_negative(limits::kMaxRate);
  if (const auto v = c.find("work_rate")) b.work_rate = v->non_negative(limits::kMaxRate);
  if (const auto v = c.find("recharge_fixed_time")) b.recharge_fixed_time = v->duration();
  if (const auto v = c.find("recharge_rate"))
    b.recharge_rate = v->positive(limits::kMinRechargeRate, limits::kMaxRechargeRate);
  c.finish();
  return b;
}

void check_tool(const model::World& world, const JsonCursor& at, const std::string& tool) {
  if (!world.depot_of_tool(tool)) at.fail("unknown tool \"" + tool + "\" (no depot keeps it)");
}

void check_worker(const model::World& world, const JsonCursor& at, const std::string& worker) {
  if (!world.find_worker(worker)) at.fail("unknown worker \"" + worker + "\"");
}

model::Uav parse_uav(const JsonCursor& c, const model::World& world) {
  c.expect_object();
  model::Uav u;
  u.id = c.at("id").as_id();
  u.type = c.optional<std::string>("type", "");
  const JsonCursor caps = c.at("capabilities");
  const std::vector<JsonCursor> tags = caps.items();
  u.capabilities.reserve(tags.size());        // no reallocation: `seen` views stay valid
  std::unordered_set<std::string_view> seen;  // hashing keeps long tag lists linear
  for (const auto& cap : tags) {
    u.capabilities.push_back(cap.as_id());
    if (!seen.insert(u.capabilities.back()).second)
      cap.fail("duplicate capability \"" + u.capabilities.back() + "\"");
  }
  if (!u.has_capability("inspect") && !u.has_capability("monitor") &&
      !u.has_capability("deliver")) {
    caps.fail("must include at least one of inspect, monitor, deliver");
  }
  if (const auto v = c.find("speed")) u.speed = v->positive(limits::kMinSpeed, limits::kMaxSpeed);
  if (const auto v = c.find("start_position")) u.start_position = v->position();
  const JsonCursor home = c.at("home_station");
  u.home_station = home.as_id();
  if (!world.find_station(u.home_station)) home.fail("unknown station \"" + u.home_station + "\"");
  if (const auto v = c.find("tool")) {
    u.tool = v->as_id();
    check_tool(world, *v, *u.tool);
  }
  if (const auto v = c.find("battery")) u.battery = parse_battery(*v);
  if (const auto v = c.find("initial_charge")) {
    u.initial_charge = v->non_negative();
    if (*u.initial_charge > u.battery.capacity) {
      v->fail("must be <= capacity (" + format_number(u.battery.capacity) + ")");
    }
  }
  if (const auto v = c.find("start_landed")) u.start_landed = v->as_bool();
  c.finish();
  return u;
}

model::ObjectiveWeights parse_weights(const JsonCursor& c) {
  c.expect_object();
  model::ObjectiveWeights w;
  const auto read = [&c](const char* key, double& field) {
    if (const auto v = c.find(key)) field = v->non_negative(limits::kMaxWeight);
  };
  read("makespan", w.makespan);
  read("weighted_completion", w.weighted_completion);
  read("travel_distance", w.travel_distance);
  read("type_cost", w.type_cost);
  read("interruption", w.interruption);
  read("deadline_excess", w.deadline_excess);
  read("unassigned", w.unassigned);
  read("crew_shortfall", w.crew_shortfall);
  c.finish();
  return w;
}

model::TypeCostTable parse_type_costs(const JsonCursor& c) {
  c.expect_object();
  model::TypeCostTable table;  // given explicitly: replaces the paper defaults entirely
  if (const auto v = c.find("default")) table.default_cost = v->non_negative(limits::kMaxTypeCost);
  if (const auto types = c.find("types")) {
    for (const auto& [type, row] : types->members()) {
      auto& costs = table.costs[type];
      for (const auto& [kind_name, value] : row.members()) {
        const model::TaskKind kind =
            parse_enum(JsonCursor(json(kind_name), value.pointer()), kTaskKinds, "task kind");
        costs[kind] = value.non_negative(limits::kMaxTypeCost);
      }
    }
  }
  c.finish();
  return table;
}

std::vector<std::string> lowered_ids(const model::Action& action) {
  std::vector<std::string> ids;
  switch (action.kind()) {
    case model::ActionKind::inspect: {
      const auto& r = std::get<model::InspectRequest>(action.request);
      for (std::size_t i = 0; i < r.waypoints.size(); ++i)
        ids.push_back(action.id + "/wp" + std::to_string(i));
      break;
    }
    case model::ActionKind::monitor:
      ids.push_back(action.id + "/monitor");
      break;
    case model::ActionKind::deliver:
      ids.push_back(action.id + "/deliver");
      break;
  }
  return ids;
}

model::Action parse_action(const JsonCursor& c) {
  c.expect_object();
  model::Action a;
  a.id = c.at("id").as_id();
  const auto kind = parse_enum(c.at("kind"), kActionKinds, "action kind");
  if (const auto v = c.find("priority")) a.priority = v->positive(limits::kMaxPriority);
  if (const auto v = c.find("arrival_time")) a.arrival_time = v->time();
  if (const auto v = c.find("deadline")) a.deadline = v->time();
  // Only the fields of this kind are looked up, so the other kinds' fields fail in finish().
  switch (kind) {
    case model::ActionKind::inspect: {
      model::InspectRequest r;
      const JsonCursor waypoints = c.at("waypoints");
      for (const auto& wp : waypoints.items()) r.waypoints.push_back(wp.position());
      if (r.waypoints.empty()) waypoints.fail("must not be empty");
      if (const auto v = c.find("time_per_waypoint")) r.time_per_waypoint = v->positive_duration();
      a.request = std::move(r);
      break;
    }
    case model::ActionKind::monitor: {
      model::MonitorRequest r;
      r.worker = c.at("worker").as_id();
      if (const auto v = c.find("crew_size"))
        r.crew_size = static_cast<int>(v->integer(1, kMaxCrewSize));
      if (const auto v = c.find("standoff")) r.standoff = v->positive(limits::kMaxCoordinate);
      if (const auto v = c.find("height"))
        r.height = v->number_in(-limits::kMaxCoordinate, limits::kMaxCoordinate);
      if (const auto v = c.find("duration")) r.duration = v->positive_duration();
      a.request = std::move(r);
      break;
    }
    case model::ActionKind::deliver: {
      model::DeliverRequest r;
      r.tool = c.at("tool").as_id();
      r.worker = c.at("worker").as_id();
      if (const auto v = c.find("handover_time")) r.handover_time = v->positive_duration();
      a.request = std::move(r);
      break;
    }
  }
  c.finish();
  return a;
}

model::Task parse_task(const JsonCursor& c) {
  c.expect_object();
  model::Task t;
  t.id = c.at("id").as_id();
  t.action_id = c.has("action_id") ? c.at("action_id").as_id() : t.id;
  t.kind = parse_enum(c.at("kind"), kTaskKinds, "task kind");
  t.capability =
      c.has("capability") ? c.at("capability").as_id() : std::string(model::to_string(t.kind));
  t.position = c.at("position").position();
  t.duration = c.at("duration").positive_duration();
  if (const auto v = c.find("crew_size"))
    t.crew_size = static_cast<int>(v->integer(1, kMaxCrewSize));
  if (const auto v = c.find("viewpoints")) {
    for (const auto& p : v->items()) t.viewpoints.push_back(p.position());
    if (t.viewpoints.size() != static_cast<std::size_t>(t.crew_size)) {
      v->fail("expected crew_size (" + std::to_string(t.crew_size) + ") viewpoints, got " +
              std::to_string(t.viewpoints.size()));
    }
  }
  if (const auto v = c.find("hard_crew")) t.hard_crew = v->as_bool();
  if (const auto v = c.find("split")) t.split = parse_enum(*v, kSplitPolicies, "split policy");
  if (const auto v = c.find("fragment_overhead")) t.fragment_overhead = v->duration();
  if (const auto v = c.find("min_fragment")) t.min_fragment = v->duration();
  if (const auto v = c.find("priority")) t.priority = v->positive(limits::kMaxPriority);
  if (const auto v = c.find("arrival_time")) t.arrival_time = v->time();
  if (const auto v = c.find("deadline")) t.deadline = v->time();
  if (const auto v = c.find("tool")) t.tool = v->as_id();
  if (const auto v = c.find("worker")) t.worker = v->as_id();
  if (const auto v = c.find("waypoint_index"))
    t.waypoint_index = static_cast<int>(v->integer(-1, INT32_MAX));
  c.finish();
  return t;
}

// --- writing ---------------------------------------------------------------------------------

json battery_json(const model::BatterySpec& b) {
  return {{"capacity", b.capacity},          {"reserve", b.reserve},
          {"travel_rate", b.travel_rate},    {"hover_rate", b.hover_rate},
          {"work_rate", b.work_rate},        {"recharge_fixed_time", b.recharge_fixed_time},
          {"recharge_rate", b.recharge_rate}};
}

json uav_json(const model::Uav& u) {
  json j = {{"id", u.id},
            {"type", u.type},
            {"capabilities", u.capabilities},
            {"speed", u.speed},
            {"start_position", vec3_json(u.start_position)},
            {"home_station", u.home_station},
            {"battery", battery_json(u.battery)}};
  if (u.tool) j["tool"] = *u.tool;
  if (u.initial_charge) j["initial_charge"] = *u.initial_charge;
  if (u.start_landed) j["start_landed"] = *u.start_landed;
  return j;
}

json world_json(const model::World& w) {
  json stations = json::array(), depots = json::array(), workers = json::array(),
       towers = json::array(), wires = json::array();
  for (const auto& s : w.stations)
    stations.push_back({{"id", s.id}, {"position", vec3_json(s.position)}});
  for (const auto& d : w.depots) {
    depots.push_back({{"id", d.id}, {"position", vec3_json(d.position)}, {"tools", d.tools}});
  }
  for (const auto& k : w.workers)
    workers.push_back({{"id", k.id}, {"position", vec3_json(k.position)}});
  for (const auto& t : w.towers) {
    towers.push_back({{"id", t.id}, {"position", vec3_json(t.position)}, {"height", t.height}});
  }
  for (const auto& e : w.wires)
    wires.push_back({{"from_tower", e.from_tower}, {"to_tower", e.to_tower}});
  return {{"stations", stations},
          {"depots", depots},
          {"workers", workers},
          {"towers", towers},
          {"wires", wires}};
}

json weights_json(const model::ObjectiveWeights& w) {
  return {{"makespan", w.makespan},
          {"weighted_completion", w.weighted_completion},
          {"travel_distance", w.travel_distance},
          {"type_cost", w.type_cost},
          {"interruption", w.interruption},
          {"deadline_excess", w.deadline_excess},
          {"unassigned", w.unassigned},
          {"crew_shortfall", w.crew_shortfall}};
}

json type_costs_json(const model::TypeCostTable& t) {
  json types = json::object();
  for (const auto& [type, row] : t.costs) {
    json costs = json::object();
    for (const auto& [kind, cost] : row) costs[std::string(model::to_string(kind))] = cost;
    types[type] = costs;
  }
  return {{"default", t.default_cost}, {"types", types}};
}

}  // namespace

void check_action_references(const model::World& world, const model::Action& action,
                             const std::string& pointer) {
  static const json kNoValue;  // the cursors below only carry pointers for the messages
  const JsonCursor worker(kNoValue, append_pointer(pointer, "worker"));
  if (const auto* m = std::get_if<model::MonitorRequest>(&action.request)) {
    check_worker(world, worker, m->worker);
  } else if (const auto* d = std::get_if<model::DeliverRequest>(&action.request)) {
    check_tool(world, JsonCursor(kNoValue, append_pointer(pointer, "tool")), d->tool);
    check_worker(world, worker, d->worker);
  }
}

model::Action action_from_json(const json& value, const std::string& pointer) {
  return parse_action(JsonCursor(value, pointer));
}

json to_json(const model::Action& a) {
  json j = {{"id", a.id},
            {"kind", std::string(model::to_string(a.kind()))},
            {"priority", a.priority},
            {"arrival_time", a.arrival_time}};
  if (a.deadline) j["deadline"] = *a.deadline;
  if (const auto* r = std::get_if<model::InspectRequest>(&a.request)) {
    json waypoints = json::array();
    for (const auto& wp : r->waypoints) waypoints.push_back(vec3_json(wp));
    j["waypoints"] = waypoints;
    j["time_per_waypoint"] = r->time_per_waypoint;
  } else if (const auto* m = std::get_if<model::MonitorRequest>(&a.request)) {
    j["worker"] = m->worker;
    j["crew_size"] = m->crew_size;
    j["standoff"] = m->standoff;
    j["height"] = m->height;
    j["duration"] = m->duration;
  } else if (const auto* d = std::get_if<model::DeliverRequest>(&a.request)) {
    j["tool"] = d->tool;
    j["worker"] = d->worker;
    j["handover_time"] = d->handover_time;
  }
  return j;
}

model::Task task_from_json(const json& value, const std::string& pointer) {
  return parse_task(JsonCursor(value, pointer));
}

json to_json(const model::Task& t) {
  json j = {{"id", t.id},
            {"action_id", t.action_id},
            {"kind", std::string(model::to_string(t.kind))},
            {"capability", t.capability},
            {"position", vec3_json(t.position)},
            {"duration", t.duration},
            {"crew_size", t.crew_size},
            {"hard_crew", t.hard_crew},
            {"split", std::string(model::to_string(t.split))},
            {"fragment_overhead", t.fragment_overhead},
            {"min_fragment", t.min_fragment},
            {"priority", t.priority},
            {"arrival_time", t.arrival_time},
            {"waypoint_index", t.waypoint_index}};
  if (!t.viewpoints.empty()) {
    json viewpoints = json::array();
    for (const auto& p : t.viewpoints) viewpoints.push_back(vec3_json(p));
    j["viewpoints"] = viewpoints;
  }
  if (t.deadline) j["deadline"] = *t.deadline;
  if (t.tool) j["tool"] = *t.tool;
  if (!t.worker.empty()) j["worker"] = t.worker;
  return j;
}

model::Scenario scenario_from_json(const json& value) {
  const JsonCursor c(value);
  c.expect_object();
  model::Scenario s;
  s.name = c.optional<std::string>("name", "");
  if (const auto v = c.find("start_time")) s.start_time = v->time();
  s.world = parse_world(c.object("world"));

  IdRegistry uavs;
  for (const auto& item : c.array("uavs")) {
    s.uavs.push_back(parse_uav(item, s.world));
    uavs.add(s.uavs.back().id, item.pointer());
  }

  // Actions and tasks: task ids (lowered and bare) share one namespace, since plans name them.
  IdRegistry actions, tasks;
  for (const auto& item : c.optional_array("actions")) {
    model::Action a = parse_action(item);
    actions.add(a.id, item.pointer());
    check_action_references(s.world, a, item.pointer());
    for (const auto& id : lowered_ids(a)) tasks.add(id, item.pointer());
    s.actions.push_back(std::move(a));
  }
  for (const auto& item : c.optional_array("tasks")) {
    model::Task t = parse_task(item);
    // A bare task is its own action unless told otherwise; its id must not pose as another
    // action's.
    if (const std::string* first = actions.where(t.id)) {
      item.at("id").fail("duplicate id \"" + t.id + "\" (first at " + *first + ")");
    }
    tasks.add(t.id, item.pointer());
    if (t.tool) check_tool(s.world, item.at("tool"), *t.tool);
    if (!t.worker.empty()) check_worker(s.world, item.at("worker"), t.worker);
    s.tasks.push_back(std::move(t));
  }

  if (const auto v = c.find("weights")) s.weights = parse_weights(*v);
  if (const auto v = c.find("type_costs")) s.type_costs = parse_type_costs(*v);
  if (const auto v = c.find("tool_handling_time")) s.tool_handling_time = v->duration();
  c.finish();
  return s;
}

void check_scenario(const model::Scenario& scenario) {
  // One source of truth: the loader's own rules. Non-finite doubles survive to_json as JSON
  // numbers that the cursor refuses ("must be finite") at the field's pointer.
  (void)scenario_from_json(to_json(scenario));
}

json to_json(const model::Scenario& s) {
  json uavs = json::array(), actions = json::array(), tasks = json::array();
  for (const auto& u : s.uavs) uavs.push_back(uav_json(u));
  for (const auto& a : s.actions) actions.push_back(to_json(a));
  for (const auto& t : s.tasks) tasks.push_back(to_json(t));
  return {{"name", s.name},
          {"start_time", s.start_time},
          {"world", world_json(s.world)},
          {"uavs", uavs},
          {"actions", actions},
          {"tasks", tasks},
          {"weights", weights_json(s.weights)},
          {"type_costs", type_costs_json(s.type_costs)},
          {"tool_handling_time", s.tool_handling_time}};
}

}  // namespace linecrew::io
