#pragma once
/// \file Trees as data: the parsed (not yet instantiated) form shared by XML and the builder.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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
  std::string id;
  NodeSpec root;
  std::string source;  ///< file name or "<text>"
  int line = 0;
};

/// A whole XML document.
struct TreeDocument {
  std::vector<TreeSpec> trees;
  std::optional<std::string> main_tree;  ///< main_tree_to_execute
  std::string source;
};

}  // namespace linecrew::bt
