#pragma once
/// \file TreeBuilder: trees made in code (produces the same TreeSpec as the XML loader).

#include <string>
#include <vector>

#include "linecrew/bt/factory.hpp"
#include "linecrew/bt/tree_spec.hpp"

namespace linecrew::bt {

/// Fluent builder:
///   TreeBuilder("Main").open("Sequence").leaf("IsReady").leaf("GoTo", {{"goal", "{g}"}})
///       .close().build(factory);
/// Attributes are XML attributes: "name", ports ("{key}", "{=}" or literals), "_autoremap".
class TreeBuilder {
 public:
  explicit TreeBuilder(std::string tree_id = "MainTree");
  /// Adds a control or decorator; following nodes are its children until close().
  TreeBuilder& open(std::string type_id, Attributes attributes = {});
  /// Adds a leaf.
  TreeBuilder& leaf(std::string type_id, Attributes attributes = {});
  /// Adds a SubTree referring to a tree registered in the factory.
  TreeBuilder& subtree(std::string tree_id, Attributes attributes = {});
  /// Closes the innermost open().
  TreeBuilder& close();
  /// The finished spec (throws std::logic_error when unbalanced or empty).
  TreeSpec spec() const;
  /// Instantiates the spec with the factory (errors are LoadError).
  Tree build(const Factory& factory, Blackboard::Ptr blackboard = nullptr) const;

 private:
  NodeSpec& add(NodeSpec node, bool open);
  std::string tree_id_;
  std::vector<NodeSpec> roots_;
  std::vector<std::size_t> open_;  ///< child-index path of the open nodes below the root
};

}  // namespace linecrew::bt
