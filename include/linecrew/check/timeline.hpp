#pragma once
/// \file Derived times, places and charges of a plan: the one place that walks a UAV's steps
/// through travel, hover, work and recharge. The validator, the objective, planners and
/// pictures read plans through it.

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/tolerance.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::check {

/// What happens around one step, derived from the plan and the fleet state.
struct StepTiming {
  model::Vec3 from = model::Vec3::Zero();  ///< where travel starts
  model::Vec3 at = model::Vec3::Zero();    ///< where the step happens
  double travel_distance = 0.0;            ///< metres
  double departure = 0.0;                  ///< travel start
  double travel_time = 0.0;                ///< seconds
  double arrival = 0.0;                    ///< departure + travel_time
  double hover = 0.0;  ///< airborne wait before the step: start - arrival (>= 0 when feasible)
  double start = 0.0;  ///< = step.start
  double end = 0.0;    ///< = step.end
  double expected_end = 0.0;  ///< end implied by the step's kind (recharge / tool / execute length)
  double charge_at_departure = 0.0;
  double charge_at_arrival = 0.0;
  double charge_at_start = 0.0;  ///< after hovering
  double charge_at_end = 0.0;
  std::optional<std::string> tool_before;  ///< carried during travel and the step
  std::optional<std::string> tool_after;
  bool landed_after = false;  ///< recharge or landed wait: leaves just in time
  bool place_known = true;    ///< false when the step names an unknown task/station/tool
};

/// The derived timeline of one UAV's plan.
struct UavTimeline {
  std::string uav;
  std::vector<StepTiming> steps;
  double end_time = 0.0;  ///< end of its last step (state ready time when it has none)
  double final_charge = 0.0;
  double distance = 0.0;  ///< metres flown
  bool uav_known = true;
};

/// Derived timelines for every UAV plan of `plan`, in plan order. Unknown references are
/// marked (place_known / uav_known) rather than thrown, so the validator can report them.
std::vector<UavTimeline> derive_timeline(
    const model::Problem& problem, const model::Plan& plan,
    const battery::BatteryModel& battery = battery::default_battery_model());

/// One UAV's timeline from a given state (used by planners to evaluate candidate sequences).
UavTimeline derive_uav_timeline(
    const ProblemIndex& index, const model::Uav& uav, const model::UavState& state,
    const std::vector<model::Step>& steps,
    const battery::BatteryModel& battery = battery::default_battery_model());

/// Where a step happens (task slot position, station, depot; `current` for an unnamed wait).
/// nullopt when it names something unknown.
std::optional<model::Vec3> step_place(const ProblemIndex& index, const model::Step& step,
                                      const model::Vec3& current);

/// Duration a step of this kind needs once started at `charge` (execute: length; recharge:
/// recharge_duration; pick/drop: tool_handling_time; wait: none → 0).
double step_duration(const ProblemIndex& index, const model::Uav& uav, const model::Step& step,
                     double charge,
                     const battery::BatteryModel& battery = battery::default_battery_model());

/// Energy a step uses between its start and end (work, tool hover, airborne wait).
double step_energy(const model::Uav& uav, const model::Step& step,
                   const battery::BatteryModel& battery);

/// Whether an execute fragment [offset, offset + length) of `task` finishes its work, given
/// `done` seconds done before the plan: later fragments of fragment-policy tasks carry
/// `fragment_overhead` that is not work. A deliver task hands its tool over then.
bool completes_task(const model::Task& task, double offset, double length, double done);


/// Getting to a step: the travel from where the UAV is and the wait until the step starts.
struct Leg {
  double distance = 0.0;     ///< metres
  double travel_time = 0.0;  ///< seconds
  double departure = 0.0;
  double arrival = 0.0;
  double hover = 0.0;  ///< start - arrival: airborne wait (negative: it cannot arrive in time)
  double charge_at_arrival = 0.0;
  double charge_at_start = 0.0;  ///< after the airborne wait
};

/// The one rule for reaching a step `distance` metres away that starts at `start`, from a UAV
/// ready at `ready` with `charge`: a landed UAV stays on the ground and leaves just in time
/// (waiting on the ground costs nothing); an airborne one leaves at once and hovers from arrival
/// to the start. derive_uav_timeline, the planners and the validator all go through it.
inline Leg leg_over(const model::Uav& uav, double distance, double ready, double charge,
                    bool landed, double start, const battery::BatteryModel& battery) {
  Leg leg;
  leg.distance = distance;
  leg.travel_time = uav.speed > 0.0 ? distance / uav.speed : 0.0;
  leg.departure = landed ? std::max(ready, start - leg.travel_time) : ready;
  leg.arrival = leg.departure + leg.travel_time;
  leg.hover = start - leg.arrival;
  leg.charge_at_arrival = charge - battery.travel_energy(uav, leg.travel_time);
  const bool on_ground = landed && distance <= kTolerance;
  leg.charge_at_start =
      leg.charge_at_arrival -
      (on_ground || leg.hover <= 0.0 ? 0.0 : battery.hover_energy(uav, leg.hover));
  return leg;
}

/// leg_over for the straight line from `from` to `place`.
inline Leg leg_to(const model::Uav& uav, const model::Vec3& from, const model::Vec3& place,
                  double ready, double charge, bool landed, double start,
                  const battery::BatteryModel& battery) {
  return leg_over(uav, model::distance(from, place), ready, charge, landed, start, battery);
}

/// Energy to fly `distance` metres (e.g. to the nearest station); infinite when the distance is.
inline double flight_energy(const model::Uav& uav, double distance,
                            const battery::BatteryModel& battery) {
  if (!(distance < std::numeric_limits<double>::infinity()))
    return std::numeric_limits<double>::infinity();
  return battery.travel_energy(uav, uav.speed > 0.0 ? distance / uav.speed : 0.0);
}

/// Energy to fly from `at` to the nearest station of `world` (0 without stations: nowhere to
/// land, nothing to keep). A UAV airborne after its last step must keep reserve + this.
inline double landing_energy(const model::Uav& uav, const model::World& world,
                             const model::Vec3& at, const battery::BatteryModel& battery) {
  const model::Station* station = world.nearest_station(at);
  return station ? flight_energy(uav, model::distance(at, station->position), battery) : 0.0;
}

}  // namespace linecrew::check
