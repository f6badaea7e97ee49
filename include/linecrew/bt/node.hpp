#pragma once
/// \file TreeNode: the base of every node, its configuration and resolved ports.

#include <any>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/clock.hpp"
#include "linecrew/bt/ports.hpp"
#include "linecrew/bt/scripting_enums.hpp"
#include "linecrew/bt/status.hpp"

namespace linecrew::bt {

class Observer;
struct NodeConditions;
struct TreeContext;

namespace detail {
/// Memory for a node or one of its buffers: from the arena of the tree a Factory is building
/// on this thread (then next to the memory allocated just before), else from the global heap.
/// Aligned to __STDCPP_DEFAULT_NEW_ALIGNMENT__.
void* allocate_node_memory(std::size_t bytes);
/// Gives back memory from allocate_node_memory() (arena memory goes with its arena).
void release_node_memory(void* pointer) noexcept;

/// Allocator of a node's own buffers (a control's children): the Factory fills them right
/// after it built the node, so they share the node's cache lines instead of lying elsewhere.
template <class T>
struct NodeAllocator {
  using value_type = T;
  /// Stateless: every instance allocates the same way.
  NodeAllocator() noexcept = default;
  /// Rebinding copy (stateless).
  template <class U>
  NodeAllocator(const NodeAllocator<U>& /*other*/) noexcept {}  // NOLINT: implicit, as std's
  /// Room for n objects (not constructed).
  T* allocate(std::size_t n) {
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
    return static_cast<T*>(allocate_node_memory(n * sizeof(T)));
  }
  /// Releases allocate()'s memory.
  void deallocate(T* pointer, std::size_t /*n*/) noexcept { release_node_memory(pointer); }
  /// All instances are interchangeable.
  template <class U>
  bool operator==(const NodeAllocator<U>& /*other*/) const noexcept {
    return true;
  }
};
}  // namespace detail

/// What a node is, as in BT.CPP's NodeType.
enum class NodeKind : std::uint8_t { Action, Condition, Control, Decorator, SubTree };
/// "Action", "Condition", "Control", "Decorator" or "SubTree".
std::string_view to_string(NodeKind kind) noexcept;

/// Which siblings a reactive control halts when a child returns RUNNING.
/// V4 (default): every other child; V3 (seed-system compatibility): only the later ones.
enum class ReactiveRule : std::uint8_t { V4, V3 };

/// Per-tree state shared by all its nodes (owned by Tree; stable address).
struct TreeContext {
  Observer* observer = nullptr;
  std::uint64_t tick = 0;
  Clock clock;
  Status last_root_status = Status::Idle;  ///< what the last Tree::tick_once() returned
};

/// A port resolved at load time: bound to a blackboard entry, a literal, or nothing.
struct PortBinding {
  enum class Kind : std::uint8_t { None, Literal, Entry };
  std::string name;
  PortDirection direction = PortDirection::Input;
  Kind kind = Kind::None;
  std::shared_ptr<Blackboard::Entry> entry;  ///< Kind::Entry
  std::any literal;                          ///< Kind::Literal, converted to the port's type
  std::string text;                          ///< the text as written ("{key}" or literal)

  /// Reads the value as T (nullopt when unbound, empty or not convertible).
  template <class T>
  std::optional<T> read() const {
    switch (kind) {
      case Kind::Entry:
        return detail::read_any<T>(entry->value);
      case Kind::Literal:
        if (const T* exact = std::any_cast<T>(&literal)) return *exact;
        if constexpr (StringConvertible<T>) {
          try {
            return T(Convert<T>::from_string(text));
          } catch (const std::exception&) {
            return std::nullopt;
          }
        }
        return std::nullopt;
      case Kind::None:
        break;
    }
    return std::nullopt;
  }
};

namespace detail {
/// A node's identity, scope, ports and scripts: read for paths, messages and observers, and
/// through pointers the node keeps, not as a whole by a tick, so it lives in its own
/// allocation (the node's tick state then fills fewer cache lines).
struct NodeInfo {
  std::string name;
  std::string type_id;
  std::string path;
  Blackboard::Ptr blackboard;
  std::vector<PortBinding> ports;  ///< never resized after construction (nodes point into it)
  std::unique_ptr<NodeConditions> conditions;
  TreeContext* context = nullptr;  ///< the tree's (set when the node joins a Tree)
  std::uint32_t uid = 0;
  int line = 0;
};
}  // namespace detail

/// Everything a node builder receives.
struct NodeConfig {
  std::string name;     ///< instance name (XML `name`, default: the type ID)
  std::string type_id;  ///< registered type, e.g. "Sequence" or "GoTo"
  Blackboard::Ptr blackboard;
  std::vector<PortBinding> ports;  ///< in the order of the manifest's PortsList
  ReactiveRule reactive_rule = ReactiveRule::V4;
  int line = 0;  ///< XML line (0 when built in code)
  /// The factory's scripting enums (never null when built by a Factory).
  std::shared_ptr<const ScriptingEnums> enums;
};

/// Base of all nodes. Call execute_tick() / halt_node(); override tick() / halt().
class TreeNode {
 public:
  explicit TreeNode(NodeConfig config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Nodes created while a Factory instantiates a tree are placed one after the other, in
  /// pre-order, in memory owned by that Tree (a tick then walks nearby memory instead of
  /// nodes scattered over the heap); any other node comes from the global heap.
  static void* operator new(std::size_t size);
  static void operator delete(void* pointer, std::size_t size) noexcept;
  /// Over-aligned node types always use the global heap.
  static void* operator new(std::size_t size, std::align_val_t alignment) {
    return ::operator new(size, alignment);
  }
  /// (The global sized forms exist only with -fsized-deallocation, not clang's default, so
  /// the unsized ones are called.)
  static void operator delete(void* pointer, std::size_t /*size*/,
                              std::align_val_t alignment) noexcept {
    ::operator delete(pointer, alignment);
  }
  /// Placement and nothrow forms, so that `new (place) Node(...)` and
  /// `new (std::nothrow) Node(...)` keep working for node types.
  static void* operator new(std::size_t, void* place) noexcept { return place; }
  static void operator delete(void*, void*) noexcept {}
  static void* operator new(std::size_t size, const std::nothrow_t&) noexcept;
  static void operator delete(void* pointer, const std::nothrow_t&) noexcept;

  /// Ticks the node: calls tick() and records the returned status (IDLE is a logic error).
  /// SKIPPED is returned to the parent but not recorded: a skipped node keeps its status
  /// (normally IDLE), as in BT.CPP 4.x.
  /// Pre/post-condition scripts (NodeConditions) run around tick() when the node has any.
  Status execute_tick() {
    if (has_conditions_) [[unlikely]]
      return execute_tick_with_conditions();
    const Status result = tick();
    // One test for the two results that are not recorded: IDLE (0, an error) and SKIPPED (4).
    if ((static_cast<unsigned>(result) & 3U) == 0U) [[unlikely]] {
      if (result == Status::Idle) throw_idle_returned();
      return result;
    }
    set_status(result);
    return result;
  }
  /// Halts the node: a RUNNING node gets halt() (which halts its children first-to-last) and
  /// its `_onHalted` script; then the status becomes IDLE (a finished node is just reset).
  void halt_node() {
    if (status_ == Status::Running) {
      halt();
      if (has_conditions_) [[unlikely]]
        run_on_halted();
    }
    set_status(Status::Idle);
  }
  /// Attaches pre/post-condition scripts (done by the Factory; null removes them).
  void set_conditions(std::unique_ptr<NodeConditions> conditions) noexcept;
  /// The attached scripts, or null.
  const NodeConditions* conditions() const noexcept { return info_->conditions.get(); }

  Status status() const noexcept { return status_; }
  const std::string& name() const noexcept { return info_->name; }
  const std::string& type_id() const noexcept { return info_->type_id; }
  /// Path from the tree, e.g. "MainTree/Sequence/GoTo" (set when the node joins a Tree).
  const std::string& path() const noexcept { return info_->path; }
  /// Pre-order index in the tree (set when the node joins a Tree).
  std::uint32_t uid() const noexcept { return info_->uid; }
  /// XML line of the element (0 for nodes built in code).
  int line() const noexcept { return info_->line; }
  virtual NodeKind kind() const = 0;
  /// Children in tick order (empty for leaves).
  virtual std::span<TreeNode* const> children() const { return {}; }

  const Blackboard::Ptr& blackboard() const noexcept { return info_->blackboard; }
  const std::vector<PortBinding>& ports() const noexcept { return info_->ports; }
  /// The binding of a port by name (null when the type declares no such port).
  const PortBinding* port(std::string_view name) const noexcept;

  /// Reads an input port by name.
  template <class T>
  std::optional<T> get_input(std::string_view port_name) const {
    const PortBinding* binding = port(port_name);
    return binding ? binding->read<T>() : std::nullopt;
  }
  /// Reads an input port by its index in the type's PortsList (no string compare).
  template <class T>
  std::optional<T> get_input(std::size_t index) const {
    return index < port_count_ ? port_data_[index].read<T>() : std::nullopt;
  }
  /// Reads a required input or throws std::runtime_error naming the node and port.
  template <class T>
  T require_input(std::string_view port_name) const {
    if (auto value = get_input<T>(port_name)) return *std::move(value);
    throw_missing_input(port_name);
  }
  /// Writes an output port; false when the port is not bound to a blackboard entry.
  template <class T>
  bool set_output(std::string_view port_name, T&& value) {
    const PortBinding* binding = port(port_name);
    if (binding == nullptr || binding->kind != PortBinding::Kind::Entry) return false;
    detail::write_any(binding->entry->value, std::forward<T>(value));
    ++binding->entry->sequence;
    return true;
  }

  /// Injected time of the tree, in seconds.
  double now() const { return info_->context != nullptr ? info_->context->clock.now() : 0.0; }
  /// Number of the current root tick (1 for the first tick_once()).
  std::uint64_t tick_number() const noexcept {
    return info_->context != nullptr ? info_->context->tick : 0;
  }

 protected:
  /// The node's behaviour; must not return IDLE.
  virtual Status tick() = 0;
  /// Called by halt_node() only while RUNNING; controls and decorators halt their children.
  virtual void halt() {}
  /// Records a status change (notifies the observer, if any).
  void set_status(Status next) noexcept {
    if (next != status_) {
      if (observed_) [[unlikely]]
        notify(next);
      status_ = next;
    }
  }

 private:
  friend class Tree;
  void notify(Status next) noexcept;
  Status execute_tick_with_conditions();
  void run_on_halted();
  [[noreturn]] void throw_idle_returned() const;
  [[noreturn]] void throw_missing_input(std::string_view port_name) const;

  // What a tick reads first, then the rest (derived classes' fields follow).
  Status status_ = Status::Idle;
  bool has_conditions_ = false;  ///< info_->conditions is set
  bool observed_ = false;        ///< the tree has an observer (Tree::set_observer)
  std::uint32_t port_count_ = 0;
  std::unique_ptr<detail::NodeInfo> info_;
  const PortBinding* port_data_ = nullptr;  ///< info_->ports.data()
};

}  // namespace linecrew::bt
