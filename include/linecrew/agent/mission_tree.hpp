#pragma once
/// \file The default mission tree (share/linecrew/trees/mission.xml) and its leaf names.

#include <string_view>
#include <vector>

namespace linecrew::agent {

/// Text of the default mission tree, compiled into the library (BT.CPP v4 XML).
std::string_view default_mission_tree_xml();

/// Type IDs of every leaf the agent registers; a custom tree may use any of them.
const std::vector<std::string_view>& mission_leaf_types();

}  // namespace linecrew::agent
