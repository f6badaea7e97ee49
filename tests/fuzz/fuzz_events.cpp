// libFuzzer target: any event timeline the loader accepts (references checked), simulated on a
// fixed generated scenario (3 UAVs, 5 tasks) with behavior-tree agents. Nothing may crash, every
// plan the simulator receives must validate, and the mission must end within its time limit. Loader
// errors (io::InputError) and events the simulator refuses (std::invalid_argument) are fine.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/simulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace linecrew;
  static const model::Scenario scenario =
      planner::generate_scenario({.uavs = 3, .tasks = 5, .seed = 11});
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::EventTimeline events;
  try {
    events = sim::events_from_json(io::parse_json_text(text), scenario);
  } catch (const io::InputError&) {
    return 0;
  }
  if (events.events.size() > 64) return 0;  // keep each run short
  sim::SimConfig config;
  config.dt = 0.5;
  config.max_time = 3600.0;
  try {
    sim::Simulator simulator(scenario, events, config);
    simulator.set_validate_plans(true);
    const sim::Summary& summary = simulator.run();
    if (summary.plan_violations != 0) {
      std::fprintf(stderr, "%d plan violations\n", summary.plan_violations);
      std::abort();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
