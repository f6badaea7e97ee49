// The plan validator. Collects every violation; never stops at the first.
#include "linecrew/check/validator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "linecrew/check/timeline.hpp"
#include "linecrew/util/format.hpp"

namespace linecrew::check {

std::string_view to_string(Rule rule) {
  switch (rule) {
    case Rule::reference:
      return "reference";
    case Rule::availability:
      return "availability";
    case Rule::capability:
      return "capability";
    case Rule::crew_size:
      return "crew_size";
    case Rule::coverage:
      return "coverage";
    case Rule::split:
      return "split";
    case Rule::relay_continuity:
      return "relay_continuity";
    case Rule::timing:
      return "timing";
    case Rule::overlap:
      return "overlap";
    case Rule::battery:
      return "battery";
    case Rule::tool:
      return "tool";
    case Rule::unassignable:
      return "unassignable";
  }
  return "?";
}

std::string describe(const Violation& v) {
  std::ostringstream out;
  if (!v.uav.empty()) out << "uav " << v.uav;
  if (v.step >= 0) out << (v.uav.empty() ? "" : " ") << "step " << v.step;
  if (!v.task.empty())
    out << ((v.uav.empty() && v.step < 0) ? "task " : " (task ") << v.task
        << ((v.uav.empty() && v.step < 0) ? "" : ")");
  if (out.tellp() > 0) out << ": ";
  out << to_string(v.rule) << ": " << v.message;
  return out.str();
}

namespace {

/// One execute step of a task, located.
struct Piece {
  std::string uav;
  int step = 0;
  int slot = 0;
  double offset = 0.0;
  double length = 0.0;
  double start = 0.0;
};

std::string num(double x) {
  return util::format_significant(x);
}

bool near(double a, double b) {
  return std::abs(a - b) <= kTolerance * std::max(1.0, std::abs(a) + std::abs(b));
}

class Validator {
 public:
  Validator(const model::Problem& problem, const model::Plan& plan,
            const battery::BatteryModel& battery)
      : problem_(problem), plan_(plan), battery_(battery), index_(problem) {}

  std::vector<Violation> run() {
    check_uav_plans();
    check_tasks();
    check_unassignable();
    return std::move(out_);
  }

 private:
  void add(Rule rule, std::string uav, int step, std::string task, std::string message) {
    out_.push_back({rule, std::move(uav), step, std::move(task), std::move(message)});
  }

  void check_uav_plans() {
    std::unordered_set<std::string> seen;
    for (const auto& uav_plan : plan_.uavs) {
      if (!seen.insert(uav_plan.uav).second) {
        add(Rule::reference, uav_plan.uav, -1, "", "UAV has more than one plan");
        continue;
      }
      const model::Uav* uav = index_.uav(uav_plan.uav);
      const model::UavState* state = index_.state(uav_plan.uav);
      if (!uav) {
        add(Rule::reference, uav_plan.uav, -1, "", "unknown UAV");
        continue;
      }
      if (!state) {
        add(Rule::reference, uav_plan.uav, -1, "", "UAV has no entry in the fleet state");
        continue;
      }
      if (!state->available && !uav_plan.steps.empty()) {
        add(Rule::availability, uav->id, 0, "",
            "UAV is unavailable (lost or failed) but has steps");
      }
      check_steps(*uav, *state, uav_plan);
    }
    // UAVs the plan does not mention have an empty plan: they too may not be left stranded.
    for (const auto& uav : problem_.scenario.uavs) {
      const model::UavState* state = index_.state(uav.id);
      if (seen.count(uav.id) || !state) continue;
      model::UavPlan empty;
      empty.uav = uav.id;
      check_steps(uav, *state, empty);
    }
  }

  void check_steps(const model::Uav& uav, const model::UavState& state,
                   const model::UavPlan& uav_plan) {
    const UavTimeline timeline = derive_uav_timeline(index_, uav, state, uav_plan.steps, battery_);
    const double reserve = uav.battery.reserve;
    double previous_end = std::max(state.ready_time, problem_.state.time);
    // A UAV that starts below reserve (battery fault), or airborne too far from every station to
    // land above it, may fly straight to a recharge as its first step.
    const double start_home = home_energy(uav, state.position);
    const bool start_stranded = !state.landed && state.charge < reserve + start_home - kTolerance;
    const bool emergency = state.charge < reserve - kTolerance || start_stranded;
    for (std::size_t i = 0; i < uav_plan.steps.size(); ++i) {
      const model::Step& step = uav_plan.steps[i];
      const StepTiming& t = timeline.steps[i];
      const int k = static_cast<int>(i);
      const std::string task_id = step.kind == model::StepKind::execute ? step.task : std::string();

      // References.
      if (!t.place_known) {
        switch (step.kind) {
          case model::StepKind::execute:
            add(index_.task(step.task) ? Rule::crew_size : Rule::reference, uav.id, k, step.task,
                index_.task(step.task)
                    ? "slot " + std::to_string(step.slot) + " is outside the crew"
                    : "unknown task \"" + step.task + "\"");
            break;
          case model::StepKind::recharge:
          case model::StepKind::wait:
            add(Rule::reference, uav.id, k, "", "unknown station \"" + step.station + "\"");
            break;
          default:
            add(Rule::reference, uav.id, k, "", "no depot keeps tool \"" + step.tool + "\"");
        }
      }
      if (!std::isfinite(step.start) || !std::isfinite(step.end)) {
        add(Rule::timing, uav.id, k, task_id, "start and end must be finite");
        continue;
      }

      // Timing and overlap.
      if (step.start < previous_end - kTolerance) {
        add(Rule::overlap, uav.id, k, task_id,
            "starts at " + num(step.start) + " before the previous step ends at " +
                num(previous_end));
      } else if (t.hover < -kTolerance) {
        add(Rule::timing, uav.id, k, task_id,
            "starts at " + num(step.start) + " but cannot arrive before " + num(t.arrival) + " (" +
                num(t.travel_distance) + " m at " + num(uav.speed) + " m/s)");
      }
      if (step.kind == model::StepKind::wait) {
        if (step.end < step.start - kTolerance)
          add(Rule::timing, uav.id, k, "", "wait ends before it starts");
      } else if (!near(step.end, t.expected_end)) {
        add(Rule::timing, uav.id, k, task_id,
            "ends at " + num(step.end) + " but a " + std::string(model::to_string(step.kind)) +
                " started at " + num(step.start) + " ends at " + num(t.expected_end));
      }
      previous_end = std::max(previous_end, step.end);

      // Battery: the lowest charge of a step is at one of its segment ends (monotone model).
      const double floor = emergency && i == 0 ? 0.0 : reserve;
      const double lowest = std::min({t.charge_at_arrival, t.charge_at_start, t.charge_at_end});
      if (step.kind == model::StepKind::recharge) {
        if (std::min(t.charge_at_arrival, t.charge_at_start) < floor - kTolerance) {
          add(Rule::battery, uav.id, k, "",
              "charge " + num(std::min(t.charge_at_arrival, t.charge_at_start)) +
                  " below reserve " + num(floor) + " on the way to recharge");
        }
      } else if (lowest < reserve - kTolerance) {
        add(Rule::battery, uav.id, k, task_id,
            "charge " + num(lowest) + " below reserve " + num(reserve));
      }

      // Tools.
      if (step.kind == model::StepKind::pick_tool) {
        if (t.tool_before) {
          add(Rule::tool, uav.id, k, "",
              "picks \"" + step.tool + "\" while carrying \"" + *t.tool_before +
                  "\" (at most one tool)");
        }
      } else if (step.kind == model::StepKind::drop_tool) {
        if (t.tool_before != step.tool) {
          add(Rule::tool, uav.id, k, "", "drops \"" + step.tool + "\" which it does not carry");
        }
      }

      if (step.kind == model::StepKind::execute) check_execute(uav, step, t, k);
    }
    check_plan_end(uav, state, uav_plan, timeline, start_stranded);
  }

  double home_energy(const model::Uav& uav, const model::Vec3& at) const {
    return landing_energy(uav, problem_.scenario.world, at, battery_);
  }

  /// A plan may not strand a UAV: after its last step an airborne UAV keeps the charge to land
  /// at the nearest station above reserve. A UAV that starts stranded but can still reach a
  /// station must be sent there; one that cannot is beyond any plan and is not blamed on it.
  void check_plan_end(const model::Uav& uav, const model::UavState& state,
                      const model::UavPlan& uav_plan, const UavTimeline& timeline,
                      bool start_stranded) {
    if (!state.available) return;
    const double reserve = uav.battery.reserve;
    if (uav_plan.steps.empty()) {
      if (start_stranded && state.charge >= home_energy(uav, state.position) - kTolerance) {
        add(Rule::battery, uav.id, -1, "",
            "charge " + num(state.charge) + " is too low to land above reserve " + num(reserve) +
                " unless the plan sends it to a station now, but it has no steps");
      }
      return;
    }
    const StepTiming& last = timeline.steps.back();
    if (last.landed_after || !last.place_known) return;
    const double need = reserve + home_energy(uav, last.at);
    if (timeline.final_charge < need - kTolerance) {
      add(Rule::battery, uav.id, static_cast<int>(uav_plan.steps.size()) - 1, "",
          "ends its plan airborne with charge " + num(timeline.final_charge) +
              "; landing at the nearest station needs " + num(need) + " (reserve " + num(reserve) +
              " + the flight)");
    }
  }

  void check_execute(const model::Uav& uav, const model::Step& step, const StepTiming& t, int k) {
    const model::Task* task = index_.task(step.task);
    if (!task) return;  // reported as a reference
    if (!uav.has_capability(task->capability)) {
      add(Rule::capability, uav.id, k, task->id,
          "UAV lacks capability \"" + task->capability + "\"");
    }
    if (step.slot < 0 || step.slot >= task->crew_size) {
      if (t.place_known) {
        add(Rule::crew_size, uav.id, k, task->id,
            "slot " + std::to_string(step.slot) + " outside crew of " +
                std::to_string(task->crew_size));
      }
      return;
    }
    if (task->tool && t.tool_before != task->tool) {
      add(Rule::tool, uav.id, k, task->id,
          "needs tool \"" + *task->tool + "\" but carries " +
              (t.tool_before ? "\"" + *t.tool_before + "\"" : "none"));
    }
    if (step.start < task->arrival_time - kTolerance) {
      add(Rule::timing, uav.id, k, task->id,
          "starts at " + num(step.start) + " before the task arrives at " +
              num(task->arrival_time));
    }
    if (!(step.length > kTolerance)) {
      add(Rule::coverage, uav.id, k, task->id, "fragment length must be > 0");
    }
    pieces_[task->id].push_back({uav.id, k, step.slot, step.offset, step.length, step.start});
  }

  void check_tasks() {
    std::unordered_set<std::string> listed;
    for (const auto& u : plan_.unassignable) listed.insert(u.task);
    std::unordered_set<std::string> seen;
    for (const auto& task : problem_.tasks) {
      if (!seen.insert(task.id).second) continue;
      const auto it = pieces_.find(task.id);
      const bool finished = index_.finished(task.id);
      if (it == pieces_.end()) {
        if (!finished && !listed.count(task.id)) {
          add(Rule::coverage, "", -1, task.id,
              "task is neither planned nor listed as unassignable");
        }
        continue;
      }
      if (finished) {
        add(Rule::coverage, "", -1, task.id, "task is already finished but planned again");
        continue;
      }
      check_task_pieces(task, it->second);
    }
  }

  void check_task_pieces(const model::Task& task, std::vector<Piece>& pieces) {
    const double done = index_.done(task.id);
    std::map<int, std::vector<Piece*>> by_slot;
    for (auto& p : pieces) by_slot[p.slot].push_back(&p);
    for (auto& [slot, list] : by_slot) {
      std::sort(list.begin(), list.end(),
                [](const Piece* a, const Piece* b) { return a->offset < b->offset; });
    }
    // Crew.
    const int filled = static_cast<int>(by_slot.size());
    if (task.hard_crew && filled != task.crew_size) {
      add(Rule::crew_size, "", -1, task.id,
          "hard crew of " + std::to_string(task.crew_size) + " but " + std::to_string(filled) +
              " slot(s) filled");
    }
    // Coverage per slot.
    for (auto& [slot, list] : by_slot) {
      if (task.split == model::SplitPolicy::none && list.size() > 1) {
        add(Rule::split, list[1]->uav, list[1]->step, task.id,
            "task may not be split but slot " + std::to_string(slot) + " has " +
                std::to_string(list.size()) + " fragments");
      }
      double cursor = done;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const Piece& p = *list[i];
        const double overhead =
            (task.split == model::SplitPolicy::fragment && i > 0) ? task.fragment_overhead : 0.0;
        const double work = p.length - overhead;
        if (!near(p.offset, cursor)) {
          add(Rule::coverage, p.uav, p.step, task.id,
              "slot " + std::to_string(slot) + " fragment starts at work offset " + num(p.offset) +
                  ", expected " + num(cursor) +
                  (p.offset < cursor ? " (overlaps earlier work)" : " (gap in the work)"));
        }
        const bool last_piece = p.offset + work >= task.duration - kTolerance;
        if (task.split != model::SplitPolicy::none && task.min_fragment > 0.0 &&
            work < task.min_fragment - kTolerance && !last_piece) {
          add(Rule::split, p.uav, p.step, task.id,
              "fragment of " + num(work) + " s is shorter than the minimum " +
                  num(task.min_fragment) + " s");
        }
        cursor = p.offset + work;
      }
      if (!near(cursor, task.duration)) {
        add(Rule::coverage, list.back()->uav, list.back()->step, task.id,
            "slot " + std::to_string(slot) + " work ends at offset " + num(cursor) +
                ", task needs " + num(task.duration) + " (done before: " + num(done) + ")");
      }
    }
    // Synchronisation: none/relay tasks run as one block (start - offset constant); fragment
    // tasks start each fragment together across slots.
    if (task.split == model::SplitPolicy::fragment) {
      std::map<long long, const Piece*> first_at_offset;
      for (const auto& p : pieces) {
        const long long key = std::llround(p.offset * 1e6);
        const auto [it, inserted] = first_at_offset.emplace(key, &p);
        if (!inserted &&
            (!near(it->second->start, p.start) || !near(it->second->length, p.length))) {
          add(Rule::relay_continuity, p.uav, p.step, task.id,
              "crew members of the fragment at offset " + num(p.offset) +
                  " do not work together (start " + num(p.start) + " vs " + num(it->second->start) +
                  ")");
        }
      }
      if (task.crew_size > 1) {
        for (const auto& [slot, list] : by_slot) {
          if (list.size() != by_slot.begin()->second.size()) {
            add(Rule::relay_continuity, list.front()->uav, list.front()->step, task.id,
                "slots of a crew fragment task must share their cuts");
            break;
          }
        }
      }
    } else {
      const Piece* reference = &pieces.front();
      for (const auto& p : pieces) {
        if (p.start - p.offset < reference->start - reference->offset) reference = &p;
      }
      const double origin = reference->start - reference->offset;
      for (const auto& p : pieces) {
        if (!near(p.start - p.offset, origin)) {
          const bool relay = task.split == model::SplitPolicy::relay;
          add(Rule::relay_continuity, p.uav, p.step, task.id,
              std::string(relay ? "relay fragment" : "crew member") + " at offset " +
                  num(p.offset) + " starts at " + num(p.start) + ", expected " +
                  num(origin + p.offset) +
                  (relay ? " (fragments must be back to back, crew together)"
                         : " (crew must start together)"));
        }
      }
    }
  }

  void check_unassignable() {
    std::unordered_set<std::string> seen;
    for (const auto& u : plan_.unassignable) {
      const model::Task* task = index_.task(u.task);
      if (!task) {
        add(Rule::reference, "", -1, u.task, "unassignable entry names an unknown task");
        continue;
      }
      if (!seen.insert(u.task).second) {
        add(Rule::unassignable, "", -1, u.task, "listed as unassignable twice");
      }
      if (pieces_.count(u.task)) {
        add(Rule::unassignable, "", -1, u.task, "listed as unassignable but also planned");
      }
      if (u.reason == model::UnassignableReason::no_capable_uav) {
        for (const auto& uav : problem_.scenario.uavs) {
          const model::UavState* state = index_.state(uav.id);
          if (state && state->available && uav.has_capability(task->capability)) {
            add(Rule::unassignable, "", -1, u.task,
                "claimed no capable UAV, but " + uav.id + " has \"" + task->capability + "\"");
            break;
          }
        }
      } else if (u.reason == model::UnassignableReason::tool_missing && task->tool) {
        if (index_.depot_of_tool(*task->tool)) {
          add(Rule::unassignable, "", -1, u.task,
              "claimed tool missing, but a depot keeps \"" + *task->tool + "\"");
        }
      }
    }
  }

  const model::Problem& problem_;
  const model::Plan& plan_;
  const battery::BatteryModel& battery_;
  ProblemIndex index_;
  std::unordered_map<std::string, std::vector<Piece>> pieces_;
  std::vector<Violation> out_;
};

}  // namespace

std::vector<Violation> validate(const model::Problem& problem, const model::Plan& plan,
                                const battery::BatteryModel& battery) {
  return Validator(problem, plan, battery).run();
}

bool is_feasible(const model::Problem& problem, const model::Plan& plan,
                 const battery::BatteryModel& battery) {
  return validate(problem, plan, battery).empty();
}

}  // namespace linecrew::check
