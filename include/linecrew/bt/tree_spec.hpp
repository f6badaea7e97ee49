#pragma once
/// \file Trees as data: the parsed (not yet instantiated) form shared by XML and the builder.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "linecrew/bt/ports.hpp"

namespace linecrew::bt {

/// Attribute list in document order (name, value).
using Attributes = std::vector<std::pair<std::string, std::string>>;

/// One element: a node type with attributes and children.
struct NodeSpec {
  std::string element;  ///< XML element name (e.g. "Sequence", "Action", "SubTree")
  std::string type_id;  ///< registered type, or the subtree ID when `subtree`
  bool subtree = false;
  Attributes attributes;  ///< without the generic spelling's ID attribute
  std::vector<NodeSpec> children;
  int line = 0;

  /// Value of an attribute, if present.
  std::optional<std::string_view> attribute(std::string_view key) const;
};

/// One <BehaviorTree ID=…>.
struct TreeSpec {
  std::string id;  ///< empty for the single <BehaviorTree> without ID of a document
  NodeSpec root;
  std::string source;  ///< file name or "<text>"
  int line = 0;
};

/// One port of a SubTree as declared in <TreeNodesModel> (Groot2 writes these).
struct ModelPort {
  std::string name;
  PortDirection direction = PortDirection::Input;
  std::optional<std::string> default_value;  ///< the `default` attribute, if any
};

/// The ports <TreeNodesModel> declares for one SubTree ID.
struct SubtreeModel {
  std::vector<ModelPort> ports;
  std::string source;
  int line = 0;
};

/// A whole XML document.
struct TreeDocument {
  std::vector<TreeSpec> trees;
  std::optional<std::string> main_tree;                             ///< main_tree_to_execute
  std::map<std::string, SubtreeModel, std::less<>> subtree_models;  ///< by SubTree ID
  std::string source;
};

}  // namespace linecrew::bt
