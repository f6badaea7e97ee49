#pragma once
/// \file Factory: registry of node types and tree definitions; instantiates trees.

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "linecrew/bt/actions/condition_node.hpp"
#include "linecrew/bt/actions/simple_nodes.hpp"
#include "linecrew/bt/controls/control_node.hpp"
#include "linecrew/bt/decorators/decorator_node.hpp"
#include "linecrew/bt/load_error.hpp"
#include "linecrew/bt/node.hpp"
#include "linecrew/bt/tree.hpp"
#include "linecrew/bt/tree_spec.hpp"

namespace linecrew::bt {

/// Creates one node instance from its configuration.
using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const NodeConfig&)>;

/// Everything the factory knows about one node type.
struct NodeManifest {
  std::string type_id;
  NodeKind kind = NodeKind::Action;
  PortsList ports;
  NodeBuilder builder;
  int min_children = 0;
  int max_children = 0;  ///< -1: unbounded
};

/// The kind implied by a node class's base.
template <class T>
constexpr NodeKind kind_of() {
  if constexpr (std::is_base_of_v<ControlNode, T>) return NodeKind::Control;
  if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeKind::Decorator;
  if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeKind::Condition;
  return NodeKind::Action;
}

/// Registry of node types (all BT.CPP-named built-ins are pre-registered) and of tree
/// definitions (from XML or TreeSpec). Instantiation resolves every port at load time.
class Factory {
 public:
  Factory();

  /// Registers a type built by a callable (e.g. capturing a user context object).
  /// Child limits follow the kind (leaf 0, decorator 1, control >= 1).
  void register_builder(std::string type_id, NodeBuilder builder, PortsList ports = {},
                        NodeKind kind = NodeKind::Action);
  /// Registers a full manifest (custom child limits).
  void register_manifest(NodeManifest manifest);
  /// Registers T (constructible from const NodeConfig&; optional static provided_ports()).
  template <class T>
  void register_node(std::string type_id) {
    static_assert(std::is_base_of_v<TreeNode, T>, "T must derive from TreeNode");
    PortsList ports;
    if constexpr (requires { T::provided_ports(); }) ports = T::provided_ports();
    register_builder(
        std::move(type_id), [](const NodeConfig& config) { return std::make_unique<T>(config); },
        std::move(ports), kind_of<T>());
  }
  /// Registers a condition calling fn.
  void register_condition(std::string type_id, TickFunction fn, PortsList ports = {});
  /// Registers a synchronous action calling fn.
  void register_sync_action(std::string type_id, TickFunction fn, PortsList ports = {});
  /// Removes a type; false when unknown.
  bool unregister(std::string_view type_id);
  /// The manifest of a type, or null.
  const NodeManifest* manifest(std::string_view type_id) const;
  /// Registered type IDs, sorted.
  std::vector<std::string> registered_types() const;

  /// Builder used for leaves whose type is not registered (e.g. the dry run). Their ports
  /// are their attributes, as string inputs. Without one, unknown types are load errors.
  void set_unregistered_leaf_builder(NodeBuilder builder);
  /// Registers a name for an integer value in scripts, Switch cases and integer port literals
  /// (BT.CPP's registerScriptingEnum). Register before creating the trees that use it;
  /// re-registering a name with another value is an std::invalid_argument.
  void register_scripting_enum(std::string_view name, int value);
  /// Registers several, e.g. {{"RED", 1}, {"BLUE", 2}}.
  void register_scripting_enums(std::initializer_list<std::pair<std::string_view, int>> values);
  /// The registered scripting enums.
  const ScriptingEnums& scripting_enums() const noexcept { return *enums_; }
  /// Reactive halting rule given to ReactiveSequence/ReactiveFallback (default V4).
  void set_reactive_rule(ReactiveRule rule) noexcept { reactive_rule_ = rule; }
  ReactiveRule reactive_rule() const noexcept { return reactive_rule_; }

  /// Registers a tree definition (replacing one with the same ID).
  void register_tree(TreeSpec spec);
  /// Registers every BehaviorTree of an XML document (and its <TreeNodesModel> SubTree ports);
  /// returns its main tree: main_tree_to_execute, or its only tree's ID (a tree without ID
  /// is registered as "BehaviorTree_<n>"), or nullopt.
  std::optional<std::string> register_trees_from_text(std::string_view xml,
                                                      std::string source = "<text>");
  /// Same, from a file.
  std::optional<std::string> register_trees_from_file(const std::filesystem::path& path);
  /// IDs of registered trees, sorted.
  std::vector<std::string> registered_trees() const;

  /// Instantiates a registered tree. `blackboard` (created when null) becomes its root scope.
  Tree create_tree(std::string_view tree_id, Blackboard::Ptr blackboard = nullptr) const;
  /// Instantiates a spec that need not be registered (its SubTrees must be).
  Tree create_tree(const TreeSpec& spec, Blackboard::Ptr blackboard = nullptr) const;
  /// Registers the document and instantiates main_tree_to_execute (or its only tree).
  Tree create_tree_from_text(std::string_view xml, Blackboard::Ptr blackboard = nullptr,
                             std::string source = "<text>");
  /// Same, from a file.
  Tree create_tree_from_file(const std::filesystem::path& path,
                             Blackboard::Ptr blackboard = nullptr);

 private:
  Tree instantiate(const TreeSpec& spec, Blackboard::Ptr bb) const;
  std::optional<std::string> register_document(TreeDocument doc);
  Tree create_main_tree(TreeDocument doc, Blackboard::Ptr blackboard);
  friend struct Instantiator;

  std::map<std::string, NodeManifest, std::less<>> manifests_;
  std::map<std::string, TreeSpec, std::less<>> trees_;
  std::map<std::string, SubtreeModel, std::less<>> subtree_models_;
  int anonymous_trees_ = 0;
  NodeBuilder unregistered_leaf_builder_;
  std::shared_ptr<ScriptingEnums> enums_;
  ReactiveRule reactive_rule_ = ReactiveRule::V4;
};

}  // namespace linecrew::bt
