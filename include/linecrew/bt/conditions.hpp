#pragma once
/// \file NodeConditions: the pre/post-condition scripts of one node (`_skipIf`, `_onSuccess`,
/// ...), attached by the Factory. A node without any has none allocated and pays one null
/// check per tick (docs/bt.md, section 4).

#include <optional>
#include <string_view>

#include "linecrew/bt/script.hpp"

namespace linecrew::bt {

/// Scripts run around a node's tick, as BT.CPP 4.x.
struct NodeConditions {
  // Pre-conditions, checked in this order while the node is IDLE; `_while` also while RUNNING.
  std::optional<Script> failure_if;  ///< `_failureIf`: true -> FAILURE without ticking
  std::optional<Script> success_if;  ///< `_successIf`: true -> SUCCESS without ticking
  std::optional<Script> skip_if;     ///< `_skipIf`: true -> SKIPPED without ticking
  std::optional<Script> while_true;  ///< `_while`: false -> SKIPPED (halting a RUNNING node)
  // Post-conditions, run after a tick that finished (SUCCESS / FAILURE), or on a halt.
  std::optional<Script> on_success;  ///< `_onSuccess`
  std::optional<Script> on_failure;  ///< `_onFailure`
  std::optional<Script> post;        ///< `_post`: after either
  std::optional<Script> on_halted;   ///< `_onHalted`: when halted while RUNNING

  /// The slot for an attribute name (e.g. "_skipIf"), or null when it names no condition.
  std::optional<Script>* slot(std::string_view attribute) noexcept;
};

}  // namespace linecrew::bt
