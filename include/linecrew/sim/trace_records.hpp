#pragma once
/// \file Trace lines of mission-control records (docs/sim.md, "Trace"). One line per record,
/// each built on its own.

#include <string>

#include "linecrew/mission/records.hpp"

namespace linecrew::sim {

/// The JSON line of `record`. `delivered` is written for QueueIssued records (did the queue
/// reach its UAV?).
std::string trace_line(const mission::MissionRecord& record, bool delivered = true);

}  // namespace linecrew::sim
