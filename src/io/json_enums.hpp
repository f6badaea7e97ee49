#pragma once
// Internal: enum ⇄ string for the JSON loaders, with "unknown X "foo" (allowed: a, b)" errors.

#include <array>
#include <string>

#include "linecrew/io/json_reader.hpp"
#include "linecrew/model/action.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/task.hpp"

namespace linecrew::io::detail {

/// Parse `cursor` as one of `values`, named by the model's to_string. `what` names the enum in
/// messages ("kind", "split policy").
template <typename Enum, std::size_t N>
Enum parse_enum(const JsonCursor& cursor, const std::array<Enum, N>& values, const char* what) {
  const std::string text = cursor.as_string();
  std::string allowed;
  for (const Enum value : values) {
    if (model::to_string(value) == text) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(model::to_string(value));
  }
  cursor.fail("unknown " + std::string(what) + " \"" + text + "\" (allowed: " + allowed + ")");
}

inline constexpr std::array kActionKinds{model::ActionKind::inspect, model::ActionKind::monitor,
                                         model::ActionKind::deliver};
inline constexpr std::array kTaskKinds{model::TaskKind::inspect, model::TaskKind::monitor,
                                       model::TaskKind::deliver};
inline constexpr std::array kSplitPolicies{model::SplitPolicy::none, model::SplitPolicy::relay,
                                           model::SplitPolicy::fragment};
inline constexpr std::array kStepKinds{model::StepKind::execute, model::StepKind::recharge,
                                       model::StepKind::pick_tool, model::StepKind::drop_tool,
                                       model::StepKind::wait};
inline constexpr std::array kUnassignableReasons{
    model::UnassignableReason::no_capable_uav, model::UnassignableReason::out_of_range,
    model::UnassignableReason::tool_missing,   model::UnassignableReason::crew_unavailable,
    model::UnassignableReason::cancelled,      model::UnassignableReason::time_limit,
    model::UnassignableReason::other};

/// Largest crew a file may ask for: lowering allocates one viewpoint per member, so an absurd
/// count must be an input error rather than an allocation failure.
inline constexpr int kMaxCrewSize = 1000;

/// `[x, y, z]` as JSON.
inline nlohmann::json vec3_json(const model::Vec3& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace linecrew::io::detail
