// Factory: registration and instantiation (port resolution, child counts, subtrees).
#include "linecrew/bt/factory.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "linecrew/bt/actions/always.hpp"
#include "linecrew/bt/actions/script_action.hpp"
#include "linecrew/bt/actions/set_blackboard.hpp"
#include "linecrew/bt/actions/sleep.hpp"
#include "linecrew/bt/actions/unset_blackboard.hpp"
#include "linecrew/bt/conditions.hpp"
#include "linecrew/bt/controls/fallback.hpp"
#include "linecrew/bt/controls/if_then_else.hpp"
#include "linecrew/bt/controls/parallel.hpp"
#include "linecrew/bt/controls/parallel_all.hpp"
#include "linecrew/bt/controls/reactive_fallback.hpp"
#include "linecrew/bt/controls/reactive_sequence.hpp"
#include "linecrew/bt/controls/sequence.hpp"
#include "linecrew/bt/controls/sequence_with_memory.hpp"
#include "linecrew/bt/controls/switch_node.hpp"
#include "linecrew/bt/controls/try_catch.hpp"
#include "linecrew/bt/controls/while_do_else.hpp"
#include "linecrew/bt/decorators/delay.hpp"
#include "linecrew/bt/decorators/entry_updated.hpp"
#include "linecrew/bt/decorators/force_failure.hpp"
#include "linecrew/bt/decorators/force_running.hpp"
#include "linecrew/bt/decorators/force_success.hpp"
#include "linecrew/bt/decorators/inverter.hpp"
#include "linecrew/bt/decorators/keep_running_until_failure.hpp"
#include "linecrew/bt/decorators/loop.hpp"
#include "linecrew/bt/decorators/precondition.hpp"
#include "linecrew/bt/decorators/repeat.hpp"
#include "linecrew/bt/decorators/retry_until_successful.hpp"
#include "linecrew/bt/decorators/run_once.hpp"
#include "linecrew/bt/decorators/subtree.hpp"
#include "linecrew/bt/decorators/timeout.hpp"
#include "linecrew/bt/script.hpp"
#include "linecrew/bt/xml_loader.hpp"
#include "node_arena.hpp"

namespace linecrew::bt {

namespace {
constexpr std::size_t kMaxNodes = 100000;
/// Node nesting accepted (subtrees included). BT.CPP's bundled tinyxml2 stops at 500 XML
/// levels; the XML reader here allows a little more than this limit.
constexpr int kMaxTreeDepth = 1000;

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

Factory::Factory() : enums_(std::make_shared<ScriptingEnums>()) {
  constexpr int kMany = -1;
  register_manifest(builtin<Sequence, 1, kMany>("Sequence", NodeKind::Control));
  register_manifest(builtin<Fallback, 1, kMany>("Fallback", NodeKind::Control));
  register_manifest(builtin<AsyncSequence, 1, kMany>("AsyncSequence", NodeKind::Control));
  register_manifest(builtin<AsyncFallback, 1, kMany>("AsyncFallback", NodeKind::Control));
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
  register_manifest(builtin<TryCatch, 2, kMany>("TryCatch", NodeKind::Control));
  register_manifest(builtin<ScriptAction, 0, 0>("Script", NodeKind::Action));
  register_manifest(builtin<ScriptCondition, 0, 0>("ScriptCondition", NodeKind::Condition));
  register_manifest(builtin<Precondition, 1, 1>("Precondition", NodeKind::Decorator));
  register_manifest(builtin<UnsetBlackboard, 0, 0>("UnsetBlackboard", NodeKind::Action));
  register_manifest(builtin<LoopNode<int>, 1, 1>("LoopInt", NodeKind::Decorator));
  register_manifest(builtin<LoopNode<double>, 1, 1>("LoopDouble", NodeKind::Decorator));
  register_manifest(builtin<LoopNode<std::string>, 1, 1>("LoopString", NodeKind::Decorator));
  register_manifest(builtin<LoopNode<bool>, 1, 1>("LoopBool", NodeKind::Decorator));
  register_manifest(builtin<WasEntryUpdated, 0, 0>("WasEntryUpdated", NodeKind::Action));
  for (const auto& [id, if_not_updated] : {std::pair{"SkipUnlessUpdated", Status::Skipped},
                                           std::pair{"WaitValueUpdate", Status::Running}}) {
    NodeManifest m;
    m.type_id = id;
    m.kind = NodeKind::Decorator;
    m.ports = EntryUpdated::provided_ports();
    m.builder = [status = if_not_updated](const NodeConfig& config) {
      return std::make_unique<EntryUpdated>(config, status);
    };
    m.min_children = m.max_children = 1;
    register_manifest(std::move(m));
  }
}

void Factory::register_scripting_enum(std::string_view name, int value) {
  const bool identifier =
      !name.empty() &&
      (std::isalpha(static_cast<unsigned char>(name.front())) != 0 || name.front() == '_') &&
      std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
      });
  if (!identifier || name == "true" || name == "false") {
    throw std::invalid_argument("scripting enum '" + std::string(name) +
                                "' is not a valid script identifier");
  }
  // Copies of a factory and the trees it made share the table: copy it before changing it.
  if (enums_.use_count() > 1) enums_ = std::make_shared<ScriptingEnums>(*enums_);
  auto [it, inserted] = enums_->emplace(std::string(name), value);
  if (!inserted && it->second != value) {
    throw std::invalid_argument(
        "scripting enum '" + std::string(name) + "' registered twice with different values (" +
        std::to_string(it->second) + ", then " + std::to_string(value) + ")");
  }
}

void Factory::register_scripting_enums(
    std::initializer_list<std::pair<std::string_view, int>> values) {
  for (const auto& [name, value] : values) register_scripting_enum(name, value);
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

std::optional<std::string> Factory::register_document(TreeDocument doc) {
  for (TreeSpec& t : doc.trees) {
    if (t.id.empty()) t.id = "BehaviorTree_" + std::to_string(anonymous_trees_++);
    if (manifests_.count(t.id) != 0) {
      throw LoadError(doc.source, t.line, "BehaviorTree",
                      "the ID '" + t.id +
                          "' is the name of a registered node type; a tree must not shadow "
                          "it (BT.CPP rejects this too), rename the tree");
    }
  }
  std::optional<std::string> main = doc.main_tree;
  if (!main && doc.trees.size() == 1) main = doc.trees.front().id;
  for (auto& [id, model] : doc.subtree_models) subtree_models_.insert_or_assign(id, model);
  for (TreeSpec& t : doc.trees) register_tree(std::move(t));
  return main;
}

std::optional<std::string> Factory::register_trees_from_text(std::string_view xml,
                                                             std::string source) {
  return register_document(parse_xml(xml, std::move(source)));
}

std::optional<std::string> Factory::register_trees_from_file(const std::filesystem::path& path) {
  return register_document(parse_xml_file(path));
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

  /// `_…` attributes: the condition scripts, and `_autoremap` on a <SubTree>.
  static void check_special_attribute(const NodeSpec& spec, const std::string& src,
                                      std::string_view key) {
    NodeConditions probe;
    if (probe.slot(key) != nullptr || (spec.subtree && key == "_autoremap")) return;
    fail(spec, src,
         "unknown attribute '" + std::string(key) +
             "' (special attributes: _skipIf, _successIf, _failureIf, _while, _onSuccess, "
             "_onFailure, _post, _onHalted" +
             (spec.subtree ? ", _autoremap" : "") + ", _description, _uid, _fullpath)");
  }

  /// Parses the node's condition scripts once, bound to `bb` (a SubTree's own are bound to
  /// the parent's scope, as BT.CPP).
  void attach_conditions(TreeNode& node, const NodeSpec& spec, const Blackboard::Ptr& bb,
                         const std::string& src) {
    std::unique_ptr<NodeConditions> conditions;
    for (const auto& [key, code] : spec.attributes) {
      if (key.empty() || key.front() != '_') continue;
      if (!conditions) conditions = std::make_unique<NodeConditions>();
      std::optional<Script>* slot = conditions->slot(key);
      if (slot == nullptr) continue;
      try {
        slot->emplace(Script::compile(code, bb, factory.enums_));
      } catch (const ScriptParseError& e) {
        fail(spec, src, "attribute '" + key + "', " + e.what());
      }
    }
    if (conditions && (conditions->failure_if || conditions->success_if || conditions->skip_if ||
                       conditions->while_true || conditions->on_success || conditions->on_failure ||
                       conditions->post || conditions->on_halted)) {
      node.set_conditions(std::move(conditions));
    }
  }

  std::vector<PortBinding> resolve_ports(const NodeSpec& spec, const PortsList& ports,
                                         const Blackboard::Ptr& bb, const std::string& src) {
    for (const auto& attribute : spec.attributes) {
      const std::string& key = attribute.first;
      if (is_ignored_attribute(key)) continue;
      if (!key.empty() && key.front() == '_') {
        check_special_attribute(spec, src, key);
        continue;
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
            // A registered enum name is its integer value in a non-string port (BT.CPP).
            const auto named =
                p.type != typeid(std::string) ? factory.enums_->find(*text) : factory.enums_->end();
            b.literal = named != factory.enums_->end() ? p.parse(std::to_string(named->second))
                                                       : p.parse(*text);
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
    if (depth > kMaxTreeDepth) {
      fail(spec, src, "tree nested deeper than " + std::to_string(kMaxTreeDepth) + " levels");
    }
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
    config.enums = factory.enums_;
    std::unique_ptr<TreeNode> node;
    try {
      node = m->builder(config);
    } catch (const LoadError&) {
      throw;
    } catch (const std::exception& e) {
      fail(spec, src, e.what());
    }
    if (!node) fail(spec, src, "the builder of '" + spec.type_id + "' returned no node");
    attach_conditions(*node, spec, bb, src);
    TreeNode* raw = node.get();
    nodes.push_back(std::move(node));
    if (auto* control = dynamic_cast<ControlNode*>(raw)) {
      control->reserve_children(spec.children.size());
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

  /// The SubTree's remappings: its port attributes, completed from the <TreeNodesModel>
  /// defaults unless it auto-remaps (as BT.CPP).
  Attributes subtree_remapping(const NodeSpec& spec, const std::string& src, bool autoremap) {
    Attributes remap;
    for (const auto& [key, value] : spec.attributes) {
      if (is_ignored_attribute(key) || (!key.empty() && key.front() == '_')) continue;
      remap.emplace_back(key, value);
    }
    auto model = factory.subtree_models_.find(spec.type_id);
    if (model == factory.subtree_models_.end() || autoremap) return remap;
    for (const ModelPort& port : model->second.ports) {
      if (spec.attribute(port.name)) continue;
      if (!port.default_value) {
        fail(spec, src,
             "the <TreeNodesModel> of SubTree '" + spec.type_id + "' (" + model->second.source +
                 ":" + std::to_string(model->second.line) + ") declares port '" + port.name +
                 "' without a default, and this <SubTree> does not set it");
      }
      remap.emplace_back(port.name, *port.default_value);
    }
    return remap;
  }

  bool subtree_autoremap(const NodeSpec& spec, const std::string& src) {
    const auto value = spec.attribute("_autoremap");
    if (!value) return false;
    try {
      return Convert<bool>::from_string(*value);
    } catch (const std::exception& e) {
      fail(spec, src, std::string("_autoremap: ") + e.what());
    }
  }

  TreeNode* build_subtree(const NodeSpec& spec, const Blackboard::Ptr& bb, const std::string& src,
                          int depth) {
    if (!spec.children.empty()) fail(spec, src, "a SubTree element cannot have children");
    if (factory.manifest(spec.type_id) != nullptr) {
      fail(spec, src,
           "SubTree ID '" + spec.type_id +
               "' is the name of a registered node type; use the node directly, or rename the "
               "tree (BT.CPP rejects this too)");
    }
    auto it = factory.trees_.find(spec.type_id);
    if (it == factory.trees_.end()) fail(spec, src, "unknown subtree ID '" + spec.type_id + "'");
    if (std::find(stack.begin(), stack.end(), spec.type_id) != stack.end()) {
      std::string chain;
      for (const std::string& s : stack) chain += s + " -> ";
      fail(spec, src, "subtree cycle: " + chain + spec.type_id);
    }
    for (const auto& [key, value] : spec.attributes) {
      if (!key.empty() && key.front() == '_' && !is_ignored_attribute(key)) {
        check_special_attribute(spec, src, key);
      }
    }
    const TreeSpec& sub = it->second;
    auto child_bb = Blackboard::create(bb);
    blackboards.push_back(child_bb);
    const bool autoremap = subtree_autoremap(spec, src);
    for (const auto& [key, value] : subtree_remapping(spec, src, autoremap)) {
      if (auto k = blackboard_key(value)) {
        if (k->empty()) fail(spec, src, "port '" + key + "': empty blackboard key '{}'");
        child_bb->add_remap(key, *k == "=" ? std::string_view(key) : *k);
      } else {
        child_bb->set(key, std::string(value));  // a literal stays local to the subtree
      }
    }
    child_bb->set_auto_remap(autoremap);
    NodeConfig config;
    config.type_id = "SubTree";
    config.name = std::string(spec.attribute("name").value_or(spec.type_id));
    if (config.name.empty()) config.name = spec.type_id;
    config.blackboard = child_bb;
    config.line = spec.line;
    config.enums = factory.enums_;
    auto node = std::make_unique<SubTreeNode>(std::move(config), spec.type_id);
    attach_conditions(*node, spec, bb, src);
    SubTreeNode* raw = node.get();
    nodes.push_back(std::move(node));
    stack.push_back(spec.type_id);
    raw->set_child(build(sub.root, child_bb, sub.source, depth + 1));
    stack.pop_back();
    return raw;
  }
};

Tree Factory::instantiate(const TreeSpec& spec, Blackboard::Ptr bb) const {
  // Declared before the nodes so that it outlives them, also when building throws.
  auto arena = std::make_shared<detail::NodeArena>();
  Instantiator in{*this, {}, {}, {}};
  if (!bb) bb = Blackboard::create();
  in.blackboards.push_back(bb);
  in.stack.push_back(spec.id);
  {
    const detail::NodeArenaScope scope(*arena);
    in.build(spec.root, bb, spec.source, 0);
  }
  Tree tree(spec.id, std::move(in.nodes), std::move(in.blackboards));
  tree.arena_ = std::move(arena);
  return tree;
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

Tree Factory::create_main_tree(TreeDocument doc, Blackboard::Ptr blackboard) {
  const std::string src = doc.source;
  const std::optional<std::string> main = register_document(std::move(doc));
  if (!main) {
    throw LoadError(src, 1, "root", "several BehaviorTrees and no main_tree_to_execute attribute");
  }
  if (trees_.find(*main) == trees_.end()) {
    throw LoadError(src, 1, "root", "main_tree_to_execute '" + *main + "' is not defined");
  }
  return create_tree(*main, std::move(blackboard));
}

Tree Factory::create_tree_from_text(std::string_view xml, Blackboard::Ptr blackboard,
                                    std::string source) {
  return create_main_tree(parse_xml(xml, std::move(source)), std::move(blackboard));
}

Tree Factory::create_tree_from_file(const std::filesystem::path& path, Blackboard::Ptr blackboard) {
  return create_main_tree(parse_xml_file(path), std::move(blackboard));
}

}  // namespace linecrew::bt
