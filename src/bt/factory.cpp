// Factory: registration and instantiation (port resolution, child counts, subtrees).
#include "linecrew/bt/factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "linecrew/bt/actions/always.hpp"
#include "linecrew/bt/actions/set_blackboard.hpp"
#include "linecrew/bt/actions/sleep.hpp"
#include "linecrew/bt/controls/fallback.hpp"
#include "linecrew/bt/controls/if_then_else.hpp"
#include "linecrew/bt/controls/parallel.hpp"
#include "linecrew/bt/controls/parallel_all.hpp"
#include "linecrew/bt/controls/reactive_fallback.hpp"
#include "linecrew/bt/controls/reactive_sequence.hpp"
#include "linecrew/bt/controls/sequence.hpp"
#include "linecrew/bt/controls/sequence_with_memory.hpp"
#include "linecrew/bt/controls/switch_node.hpp"
#include "linecrew/bt/controls/while_do_else.hpp"
#include "linecrew/bt/decorators/delay.hpp"
#include "linecrew/bt/decorators/force_failure.hpp"
#include "linecrew/bt/decorators/force_running.hpp"
#include "linecrew/bt/decorators/force_success.hpp"
#include "linecrew/bt/decorators/inverter.hpp"
#include "linecrew/bt/decorators/keep_running_until_failure.hpp"
#include "linecrew/bt/decorators/repeat.hpp"
#include "linecrew/bt/decorators/retry_until_successful.hpp"
#include "linecrew/bt/decorators/run_once.hpp"
#include "linecrew/bt/decorators/subtree.hpp"
#include "linecrew/bt/decorators/timeout.hpp"
#include "linecrew/bt/xml_loader.hpp"

namespace linecrew::bt {

namespace {
constexpr std::size_t kMaxNodes = 100000;
constexpr int kMaxDepth = 256;

bool is_ignored_attribute(std::string_view a) {
  return a == "name" || a == "_description" || a == "_uid" || a == "_fullpath";
}

/// "{key}" -> "key" (also "{=}" -> "="); nullopt for literals.
std::optional<std::string_view> blackboard_key(std::string_view text) {
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}') {
    return text.substr(1, text.size() - 2);
  }
  return std::nullopt;
}

template <class T, int Min, int Max>
NodeManifest builtin(std::string id, NodeKind kind) {
  NodeManifest m;
  m.type_id = std::move(id);
  m.kind = kind;
  if constexpr (requires { T::provided_ports(); }) m.ports = T::provided_ports();
  m.builder = [](const NodeConfig& config) { return std::make_unique<T>(config); };
  m.min_children = Min;
  m.max_children = Max;
  return m;
}

std::string children_rule(const NodeManifest& m) {
  if (m.max_children == 0) return "no children";
  if (m.min_children == m.max_children) {
    return "exactly " + std::to_string(m.min_children) +
           (m.min_children == 1 ? " child" : " children");
  }
  if (m.max_children < 0) {
    return "at least " + std::to_string(m.min_children) +
           (m.min_children == 1 ? " child" : " children");
  }
  return std::to_string(m.min_children) + " to " + std::to_string(m.max_children) + " children";
}
}  // namespace

Factory::Factory() {
  constexpr int kMany = -1;
  register_manifest(builtin<Sequence, 1, kMany>("Sequence", NodeKind::Control));
  register_manifest(builtin<Fallback, 1, kMany>("Fallback", NodeKind::Control));
  register_manifest(builtin<SequenceWithMemory, 1, kMany>("SequenceWithMemory", NodeKind::Control));
  register_manifest(builtin<ReactiveSequence, 1, kMany>("ReactiveSequence", NodeKind::Control));
  register_manifest(builtin<ReactiveFallback, 1, kMany>("ReactiveFallback", NodeKind::Control));
  register_manifest(builtin<Parallel, 1, kMany>("Parallel", NodeKind::Control));
  register_manifest(builtin<ParallelAll, 1, kMany>("ParallelAll", NodeKind::Control));
  register_manifest(builtin<IfThenElse, 2, 3>("IfThenElse", NodeKind::Control));
  register_manifest(builtin<WhileDoElse, 2, 3>("WhileDoElse", NodeKind::Control));
  register_manifest(builtin<Switch<2>, 3, 3>("Switch2", NodeKind::Control));
  register_manifest(builtin<Switch<3>, 4, 4>("Switch3", NodeKind::Control));
  register_manifest(builtin<Switch<4>, 5, 5>("Switch4", NodeKind::Control));
  register_manifest(builtin<Switch<5>, 6, 6>("Switch5", NodeKind::Control));
  register_manifest(builtin<Switch<6>, 7, 7>("Switch6", NodeKind::Control));
  register_manifest(builtin<Inverter, 1, 1>("Inverter", NodeKind::Decorator));
  register_manifest(builtin<ForceSuccess, 1, 1>("ForceSuccess", NodeKind::Decorator));
  register_manifest(builtin<ForceFailure, 1, 1>("ForceFailure", NodeKind::Decorator));
  register_manifest(builtin<ForceRunning, 1, 1>("ForceRunning", NodeKind::Decorator));
  register_manifest(builtin<Repeat, 1, 1>("Repeat", NodeKind::Decorator));
  register_manifest(
      builtin<RetryUntilSuccessful, 1, 1>("RetryUntilSuccessful", NodeKind::Decorator));
  register_manifest(
      builtin<KeepRunningUntilFailure, 1, 1>("KeepRunningUntilFailure", NodeKind::Decorator));
  register_manifest(builtin<RunOnce, 1, 1>("RunOnce", NodeKind::Decorator));
  register_manifest(builtin<Timeout, 1, 1>("Timeout", NodeKind::Decorator));
  register_manifest(builtin<Delay, 1, 1>("Delay", NodeKind::Decorator));
  register_manifest(builtin<AlwaysSuccess, 0, 0>("AlwaysSuccess", NodeKind::Action));
  register_manifest(builtin<AlwaysFailure, 0, 0>("AlwaysFailure", NodeKind::Action));
  register_manifest(builtin<SetBlackboard, 0, 0>("SetBlackboard", NodeKind::Action));
  register_manifest(builtin<Sleep, 0, 0>("Sleep", NodeKind::Action));
}

void Factory::register_manifest(NodeManifest manifest) {
  if (manifest.type_id.empty() || manifest.type_id == "SubTree") {
    throw std::invalid_argument("invalid node type ID '" + manifest.type_id + "'");
  }
  if (!manifest.builder) {
    throw std::invalid_argument("node type '" + manifest.type_id + "' has no builder");
  }
  std::string id = manifest.type_id;
  manifests_.insert_or_assign(std::move(id), std::move(manifest));
}

void Factory::register_builder(std::string type_id, NodeBuilder builder, PortsList ports,
                               NodeKind kind) {
  NodeManifest m;
  m.type_id = std::move(type_id);
  m.kind = kind;
  m.ports = std::move(ports);
  m.builder = std::move(builder);
  switch (kind) {
    case NodeKind::Action:
    case NodeKind::Condition:
      m.min_children = m.max_children = 0;
      break;
    case NodeKind::Decorator:
    case NodeKind::SubTree:
      m.min_children = m.max_children = 1;
      break;
    case NodeKind::Control:
      m.min_children = 1;
      m.max_children = -1;
      break;
  }
  register_manifest(std::move(m));
}

void Factory::register_condition(std::string type_id, TickFunction fn, PortsList ports) {
  register_builder(
      std::move(type_id),
      [fn = std::move(fn)](const NodeConfig& c) {
        return std::make_unique<SimpleConditionNode>(c, fn);
      },
      std::move(ports), NodeKind::Condition);
}

void Factory::register_sync_action(std::string type_id, TickFunction fn, PortsList ports) {
  register_builder(
      std::move(type_id),
      [fn = std::move(fn)](const NodeConfig& c) {
        return std::make_unique<SimpleActionNode>(c, fn);
      },
      std::move(ports), NodeKind::Action);
}

bool Factory::unregister(std::string_view type_id) {
  auto it = manifests_.find(type_id);
  if (it == manifests_.end()) return false;
  manifests_.erase(it);
  return true;
}

const NodeManifest* Factory::manifest(std::string_view type_id) const {
  auto it = manifests_.find(type_id);
  return it == manifests_.end() ? nullptr : &it->second;
}

std::vector<std::string> Factory::registered_types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : manifests_) out.push_back(k);
  return out;
}

void Factory::set_unregistered_leaf_builder(NodeBuilder builder) {
  unregistered_leaf_builder_ = std::move(builder);
}

void Factory::register_tree(TreeSpec spec) {
  std::string id = spec.id;
  trees_.insert_or_assign(std::move(id), std::move(spec));
}

std::optional<std::string> Factory::register_trees_from_text(std::string_view xml,
                                                             std::string source) {
  TreeDocument doc = parse_xml(xml, std::move(source));
  for (TreeSpec& t : doc.trees) register_tree(std::move(t));
  return doc.main_tree;
}

std::optional<std::string> Factory::register_trees_from_file(const std::filesystem::path& path) {
  TreeDocument doc = parse_xml_file(path);
  for (TreeSpec& t : doc.trees) register_tree(std::move(t));
  return doc.main_tree;
}

std::vector<std::string> Factory::registered_trees() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : trees_) out.push_back(k);
  return out;
}

// Instantiation ---------------------------------------------------------------------------------
struct Instantiator {
  const Factory& factory;
  std::vector<std::unique_ptr<TreeNode>> nodes;
  std::vector<Blackboard::Ptr> blackboards;
  std::vector<std::string> stack;  // tree IDs being expanded

  [[noreturn]] static void fail(const NodeSpec& spec, const std::string& source,
                                const std::string& message) {
    throw LoadError(source, spec.line, spec.element, message);
  }

  std::vector<PortBinding> resolve_ports(const NodeSpec& spec, const PortsList& ports,
                                         const Blackboard::Ptr& bb, const std::string& src) {
    for (const auto& attribute : spec.attributes) {
      const std::string& key = attribute.first;
      if (is_ignored_attribute(key)) continue;
      if (!key.empty() && key.front() == '_') {
        fail(spec, src,
             "attribute '" + key +
                 "': pre/post-condition scripts and special attributes are not supported");
      }
      const bool known =
          std::any_of(ports.begin(), ports.end(), [&](const PortInfo& p) { return p.name == key; });
      if (!known) {
        std::string names;
        for (const PortInfo& p : ports) names += (names.empty() ? "" : ", ") + p.name;
        fail(spec, src,
             "unknown port '" + key + "' for node type '" + spec.type_id +
                 "' (ports: " + (names.empty() ? "none" : names) + ")");
      }
    }
    std::vector<PortBinding> out;
    out.reserve(ports.size());
    for (const PortInfo& p : ports) {
      PortBinding b;
      b.name = p.name;
      b.direction = p.direction;
      std::optional<std::string> text;
      if (auto a = spec.attribute(p.name)) {
        text = std::string(*a);
      } else {
        text = p.default_value;
      }
      if (!text) {
        if (p.required) fail(spec, src, "missing required port '" + p.name + "'");
        out.push_back(std::move(b));
        continue;
      }
      b.text = *text;
      if (auto key = blackboard_key(*text)) {
        const std::string_view k = *key == "=" ? std::string_view(p.name) : *key;
        if (k.empty()) fail(spec, src, "port '" + p.name + "': empty blackboard key '{}'");
        b.kind = PortBinding::Kind::Entry;
        b.entry = bb->get_or_create_entry(k);
      } else {
        if (p.direction == PortDirection::Output) {
          fail(spec, src,
               "output port '" + p.name + "' needs a blackboard key like {key}, not the literal '" +
                   *text + "'");
        }
        b.kind = PortBinding::Kind::Literal;
        if (p.parse) {
          try {
            b.literal = p.parse(*text);
          } catch (const std::exception& e) {
            fail(spec, src, "port '" + p.name + "': " + e.what());
          }
        } else if (p.type != typeid(void)) {
          fail(spec, src, "port '" + p.name + "' has a type without string conversion; use {key}");
        }
      }
      out.push_back(std::move(b));
    }
    return out;
  }

  TreeNode* build(const NodeSpec& spec, const Blackboard::Ptr& bb, const std::string& src,
                  int depth) {
    if (depth > kMaxDepth) fail(spec, src, "tree nested deeper than 256 levels");
    if (nodes.size() >= kMaxNodes) fail(spec, src, "tree larger than 100000 nodes");
    if (spec.subtree) return build_subtree(spec, bb, src, depth);

    const NodeManifest* m = factory.manifest(spec.type_id);
    NodeManifest synthesized;
    if (m == nullptr) {
      if (!spec.children.empty() || !factory.unregistered_leaf_builder_) {
        fail(spec, src, "unknown node type '" + spec.type_id + "'");
      }
      synthesized.type_id = spec.type_id;
      synthesized.builder = factory.unregistered_leaf_builder_;
      for (const auto& [key, value] : spec.attributes) {
        if (is_ignored_attribute(key) || (!key.empty() && key.front() == '_')) continue;
        PortInfo p = inout_port<std::string>(key);
        p.required = false;
        synthesized.ports.push_back(std::move(p));
      }
      m = &synthesized;
    }
    const int count = static_cast<int>(spec.children.size());
    if (count < m->min_children || (m->max_children >= 0 && count > m->max_children)) {
      fail(spec, src,
           "'" + spec.type_id + "' needs " + children_rule(*m) + ", got " + std::to_string(count));
    }
    NodeConfig config;
    config.type_id = spec.type_id;
    config.name = std::string(spec.attribute("name").value_or(spec.type_id));
    if (config.name.empty()) config.name = spec.type_id;
    config.blackboard = bb;
    config.ports = resolve_ports(spec, m->ports, bb, src);
    config.reactive_rule = factory.reactive_rule_;
    config.line = spec.line;
    std::unique_ptr<TreeNode> node;
    try {
      node = m->builder(config);
    } catch (const LoadError&) {
      throw;
    } catch (const std::exception& e) {
      fail(spec, src, e.what());
    }
    if (!node) fail(spec, src, "the builder of '" + spec.type_id + "' returned no node");
    TreeNode* raw = node.get();
    nodes.push_back(std::move(node));
    if (auto* control = dynamic_cast<ControlNode*>(raw)) {
      for (const NodeSpec& child : spec.children) {
        control->add_child(build(child, bb, src, depth + 1));
      }
    } else if (auto* decorator = dynamic_cast<DecoratorNode*>(raw)) {
      if (count != 1) fail(spec, src, "a decorator needs exactly 1 child");
      decorator->set_child(build(spec.children.front(), bb, src, depth + 1));
    } else if (count != 0) {
      fail(spec, src, "'" + spec.type_id + "' is a leaf and cannot have children");
    }
    return raw;
  }

  TreeNode* build_subtree(const NodeSpec& spec, const Blackboard::Ptr& bb, const std::string& src,
                          int depth) {
    if (!spec.children.empty()) fail(spec, src, "a SubTree element cannot have children");
    auto it = factory.trees_.find(spec.type_id);
    if (it == factory.trees_.end()) fail(spec, src, "unknown subtree ID '" + spec.type_id + "'");
    if (std::find(stack.begin(), stack.end(), spec.type_id) != stack.end()) {
      std::string chain;
      for (const std::string& s : stack) chain += s + " -> ";
      fail(spec, src, "subtree cycle: " + chain + spec.type_id);
    }
    const TreeSpec& sub = it->second;
    auto child_bb = Blackboard::create(bb);
    blackboards.push_back(child_bb);
    bool autoremap = false;
    for (const auto& [key, value] : spec.attributes) {
      if (is_ignored_attribute(key)) continue;
      if (key == "_autoremap") {
        try {
          autoremap = Convert<bool>::from_string(value);
        } catch (const std::exception& e) {
          fail(spec, src, std::string("_autoremap: ") + e.what());
        }
      } else if (!key.empty() && key.front() == '_') {
        fail(spec, src,
             "attribute '" + key +
                 "': pre/post-condition scripts and special attributes are not supported");
      } else if (auto k = blackboard_key(value)) {
        if (k->empty()) fail(spec, src, "port '" + key + "': empty blackboard key '{}'");
        child_bb->add_remap(key, *k == "=" ? std::string_view(key) : *k);
      } else {
        child_bb->set(key, std::string(value));
      }
    }
    child_bb->set_auto_remap(autoremap);
    NodeConfig config;
    config.type_id = "SubTree";
    config.name = std::string(spec.attribute("name").value_or(spec.type_id));
    if (config.name.empty()) config.name = spec.type_id;
    config.blackboard = child_bb;
    config.line = spec.line;
    auto node = std::make_unique<SubTreeNode>(std::move(config), spec.type_id);
    SubTreeNode* raw = node.get();
    nodes.push_back(std::move(node));
    stack.push_back(spec.type_id);
    raw->set_child(build(sub.root, child_bb, sub.source, depth + 1));
    stack.pop_back();
    return raw;
  }
};

Tree Factory::instantiate(const TreeSpec& spec, Blackboard::Ptr bb) const {
  Instantiator in{*this, {}, {}, {}};
  if (!bb) bb = Blackboard::create();
  in.blackboards.push_back(bb);
  in.stack.push_back(spec.id);
  in.build(spec.root, bb, spec.source, 0);
  return Tree(spec.id, std::move(in.nodes), std::move(in.blackboards));
}

Tree Factory::create_tree(std::string_view tree_id, Blackboard::Ptr blackboard) const {
  auto it = trees_.find(tree_id);
  if (it == trees_.end()) {
    throw LoadError("<factory>", 0, "", "no BehaviorTree with ID '" + std::string(tree_id) + "'");
  }
  return instantiate(it->second, std::move(blackboard));
}

Tree Factory::create_tree(const TreeSpec& spec, Blackboard::Ptr blackboard) const {
  return instantiate(spec, std::move(blackboard));
}

namespace {
std::string main_tree_of(const TreeDocument& doc) {
  if (doc.main_tree) return *doc.main_tree;
  if (doc.trees.size() == 1) return doc.trees.front().id;
  throw LoadError(doc.source, 1, "root",
                  "several BehaviorTrees and no main_tree_to_execute attribute");
}
}  // namespace

Tree Factory::create_tree_from_text(std::string_view xml, Blackboard::Ptr blackboard,
                                    std::string source) {
  TreeDocument doc = parse_xml(xml, std::move(source));
  const std::string main = main_tree_of(doc);
  const std::string src = doc.source;
  for (TreeSpec& t : doc.trees) register_tree(std::move(t));
  if (trees_.find(main) == trees_.end()) {
    throw LoadError(src, 1, "root", "main_tree_to_execute '" + main + "' is not defined");
  }
  return create_tree(main, std::move(blackboard));
}

Tree Factory::create_tree_from_file(const std::filesystem::path& path, Blackboard::Ptr blackboard) {
  TreeDocument doc = parse_xml_file(path);
  const std::string main = main_tree_of(doc);
  const std::string src = doc.source;
  for (TreeSpec& t : doc.trees) register_tree(std::move(t));
  if (trees_.find(main) == trees_.end()) {
    throw LoadError(src, 1, "root", "main_tree_to_execute '" + main + "' is not defined");
  }
  return create_tree(main, std::move(blackboard));
}

}  // namespace linecrew::bt
