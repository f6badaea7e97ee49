#pragma once
/// \file What a simulated mission achieved: mission control's summary (mission/summary.hpp)
/// completed with what the simulated world measured.

#include "linecrew/mission/summary.hpp"

namespace linecrew::sim {

using mission::format_summary;
using mission::Summary;
using mission::TaskFate;
using mission::TaskReport;
using mission::to_json;
using mission::UavReport;

}  // namespace linecrew::sim
