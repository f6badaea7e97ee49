// libFuzzer target: the event-timeline loader with extreme numbers (seed corpus
// corpus/events_loader: 1e308, -1e308, denormals, values at and just beyond every bound). Any
// timeline the loader accepts (references checked against a fixed generated scenario) must hold
// only numbers within the bounds of include/linecrew/io/limits.hpp, lower to tasks with finite
// positions, and write back as JSON without null that loads to the same timeline.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "linecrew/io/json.hpp"
#include "linecrew/io/limits.hpp"
#include "linecrew/model/lowering.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/events_json.hpp"

namespace {

using namespace linecrew;
namespace limits = io::limits;

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

bool within(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

bool position_ok(const model::Vec3& p, double bound) {
  return within(p.x(), -bound, bound) && within(p.y(), -bound, bound) &&
         within(p.z(), -bound, bound);
}

void check_action(const model::Action& a, const model::World& world) {
  require(within(a.priority, 0.0, limits::kMaxPriority) && a.priority > 0.0, "priority");
  require(within(a.arrival_time, -limits::kMaxTime, limits::kMaxTime), "arrival_time");
  require(!a.deadline || within(*a.deadline, -limits::kMaxTime, limits::kMaxTime), "deadline");
  for (const model::Task& task : model::lower(a, world)) {
    require(position_ok(task.position, 3 * limits::kMaxCoordinate), "lowered position");
    for (const auto& v : task.viewpoints)
      require(position_ok(v, 3 * limits::kMaxCoordinate), "lowered viewpoint");
    require(within(task.duration, 0.0, limits::kMaxTime) && task.duration > 0.0, "duration");
  }
}

void check_event(const sim::Event& event, const model::World& world) {
  require(within(event.time, 0.0, limits::kMaxTime), "event time");
  std::visit(
      [&](const auto& body) {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, sim::NewAction> || std::is_same_v<T, sim::UpdateAction>) {
          check_action(body.action, world);
        } else if constexpr (std::is_same_v<T, sim::BatteryDrop>) {
          require(within(body.amount, 0.0, limits::kMaxEnergy) && body.amount > 0, "amount");
        } else if constexpr (std::is_same_v<T, sim::DrainFactor>) {
          require(within(body.factor, 0.0, limits::kMaxDrainFactor) && body.factor > 0, "factor");
        } else if constexpr (std::is_same_v<T, sim::CommDropout>) {
          require(within(body.until, event.time, limits::kMaxTime), "until");
        } else if constexpr (std::is_same_v<T, sim::WorkerMove>) {
          for (const auto& p : body.path)
            require(position_ok(p, limits::kMaxCoordinate), "worker path");
          require(within(body.speed, limits::kMinSpeed, limits::kMaxSpeed), "worker speed");
        }
      },
      event.body);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const model::Scenario scenario =
      planner::generate_scenario({.uavs = 3, .tasks = 5, .seed = 11});
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::EventTimeline events;
  try {
    events = sim::events_from_json(io::parse_json_text(text), scenario);
  } catch (const io::InputError&) {
    return 0;
  }
  for (const sim::Event& event : events.events) check_event(event, scenario.world);
  const std::string written = sim::to_json(events).dump();
  require(written.find("null") == std::string::npos, "null in the written timeline");
  const sim::EventTimeline again = sim::events_from_json(io::parse_json_text(written), scenario);
  require(again == events, "written timeline loads back to the same events");
  return 0;
}
