// Uses linecrew::dds from an install: a beacon through the generated wire type and back, and a
// queue over the in-memory bus. Exit 0 when both arrive unchanged.
#include <iostream>

#include "linecrew/dds/memory_bus.hpp"
#include "linecrew/dds/wire.hpp"

int main() {
  using namespace linecrew;
  agent::Beacon beacon;
  beacon.uav = "UAV-1";
  beacon.charge = 512.5;
  const auto sample = dds::to_wire(beacon);
  const bool wire_ok = dds::from_wire(sample.get()) == beacon;

  dds::MemoryBus bus;
  auto planner = bus.connect(dds::Endpoints::planner());
  auto agent = bus.connect(dds::Endpoints::agent("UAV-1"));
  agent::TaskQueue queue;
  queue.uav = "UAV-1";
  queue.plan_version = 3;
  planner->send(queue);
  dds::Inbox inbox;
  agent->poll(inbox);
  const bool bus_ok = inbox.queues.size() == 1 && inbox.queues[0] == queue;
  std::cout << "linecrew::dds consumer: wire " << (wire_ok ? "ok" : "FAILED") << ", bus "
            << (bus_ok ? "ok" : "FAILED") << " (type " << dds::spec(dds::Topic::beacon).type_name
            << ")\n";
  return wire_ok && bus_ok ? 0 : 1;
}
