// Statuses, conversions, blackboard, TreeNode, observers, errors.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/conditions.hpp"
#include "linecrew/bt/load_error.hpp"
#include "linecrew/bt/node.hpp"
#include "linecrew/bt/observer.hpp"
#include "linecrew/bt/ports.hpp"
#include "linecrew/bt/status.hpp"
#include "linecrew/bt/tree_spec.hpp"
#include "node_arena.hpp"

namespace linecrew::bt {

std::string_view to_string(Status status) noexcept {
  switch (status) {
    case Status::Idle:
      return "IDLE";
    case Status::Running:
      return "RUNNING";
    case Status::Success:
      return "SUCCESS";
    case Status::Failure:
      return "FAILURE";
    case Status::Skipped:
      return "SKIPPED";
  }
  return "?";
}

std::optional<Status> status_from_string(std::string_view text) noexcept {
  for (Status s :
       {Status::Idle, Status::Running, Status::Success, Status::Failure, Status::Skipped}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

std::string_view to_string(NodeKind kind) noexcept {
  switch (kind) {
    case NodeKind::Action:
      return "Action";
    case NodeKind::Condition:
      return "Condition";
    case NodeKind::Control:
      return "Control";
    case NodeKind::Decorator:
      return "Decorator";
    case NodeKind::SubTree:
      return "SubTree";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() &&
         (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

template <class T>
T parse_integer(std::string_view text) {
  const std::string_view t = trim(text);
  T value{};
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (!t.empty() && t.front() == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (t.empty() || ec != std::errc() || ptr != end) {
    throw std::invalid_argument("not an integer: '" + std::string(text) + "'");
  }
  return value;
}

double parse_double(std::string_view text) {
  const std::string t(trim(text));
  if (t.empty()) throw std::invalid_argument("not a number: ''");
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE) {
    throw std::invalid_argument("not a number: '" + std::string(text) + "'");
  }
  return value;
}
}  // namespace

int Convert<int>::from_string(std::string_view text) {
  return parse_integer<int>(text);
}
long Convert<long>::from_string(std::string_view text) {
  return parse_integer<long>(text);
}
long long Convert<long long>::from_string(std::string_view text) {
  return parse_integer<long long>(text);
}
unsigned Convert<unsigned>::from_string(std::string_view text) {
  return parse_integer<unsigned>(text);
}
unsigned long Convert<unsigned long>::from_string(std::string_view text) {
  return parse_integer<unsigned long>(text);
}
double Convert<double>::from_string(std::string_view text) {
  return parse_double(text);
}
float Convert<float>::from_string(std::string_view text) {
  return static_cast<float>(parse_double(text));
}
Status Convert<Status>::from_string(std::string_view text) {
  const std::optional<Status> s = status_from_string(trim(text));
  if (!s || *s == Status::Idle) {
    throw std::invalid_argument("not a status (SUCCESS, FAILURE, SKIPPED or RUNNING): '" +
                                std::string(text) + "'");
  }
  return *s;
}

bool Convert<bool>::from_string(std::string_view text) {
  const std::string_view t = trim(text);
  if (t == "true" || t == "True" || t == "TRUE" || t == "1") return true;
  if (t == "false" || t == "False" || t == "FALSE" || t == "0") return false;
  throw std::invalid_argument("not a boolean: '" + std::string(text) + "'");
}

// ---------------------------------------------------------------------------------------------
namespace detail {
std::optional<std::string> any_to_string(const std::any& v) {
  if (const auto* s = std::any_cast<std::string>(&v)) return *s;
  if (const auto* b = std::any_cast<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::any_cast<int>(&v)) return std::to_string(*i);
  if (const auto* l = std::any_cast<long>(&v)) return std::to_string(*l);
  if (const auto* ll = std::any_cast<long long>(&v)) return std::to_string(*ll);
  if (const auto* u = std::any_cast<unsigned>(&v)) return std::to_string(*u);
  if (const auto* ul = std::any_cast<unsigned long>(&v)) return std::to_string(*ul);
  if (const auto* d = std::any_cast<double>(&v)) {
    std::ostringstream out;
    out.precision(17);
    out << *d;
    return out.str();
  }
  if (const auto* f = std::any_cast<float>(&v)) {
    std::ostringstream out;
    out << *f;
    return out.str();
  }
  return std::nullopt;
}

std::optional<double> any_to_double(const std::any& v) {
  if (const auto* b = std::any_cast<bool>(&v)) return *b ? 1.0 : 0.0;
  if (const auto* i = std::any_cast<int>(&v)) return *i;
  if (const auto* l = std::any_cast<long>(&v)) return static_cast<double>(*l);
  if (const auto* ll = std::any_cast<long long>(&v)) return static_cast<double>(*ll);
  if (const auto* u = std::any_cast<unsigned>(&v)) return *u;
  if (const auto* ul = std::any_cast<unsigned long>(&v)) return static_cast<double>(*ul);
  if (const auto* d = std::any_cast<double>(&v)) return *d;
  if (const auto* f = std::any_cast<float>(&v)) return *f;
  return std::nullopt;
}
}  // namespace detail

// ---------------------------------------------------------------------------------------------
Blackboard::Blackboard(Ptr parent)
    : parent_(std::move(parent)), entries_store_(std::make_shared<std::deque<Entry>>()) {}

Blackboard::Ptr Blackboard::create(Ptr parent) {
  return Ptr(new Blackboard(std::move(parent)));
}

std::shared_ptr<Blackboard::Entry> Blackboard::new_entry() {
  Entry& entry = entries_store_->emplace_back();
  return std::shared_ptr<Entry>(entries_store_, &entry);
}

Blackboard& Blackboard::root() noexcept {
  Blackboard* b = this;
  while (b->parent_) b = b->parent_.get();
  return *b;
}

void Blackboard::add_remap(std::string_view key, std::string_view parent_key) {
  if (!parent_) throw std::logic_error("Blackboard::add_remap on a root blackboard");
  entries_.insert_or_assign(std::string(key), parent_->get_or_create_entry(parent_key));
}

std::shared_ptr<Blackboard::Entry> Blackboard::find_entry(std::string_view key) const {
  if (!key.empty() && key.front() == '@') {
    const Blackboard* b = this;
    while (b->parent_) b = b->parent_.get();
    if (b != this) return b->find_entry(key.substr(1));
    key.remove_prefix(1);
  }
  if (auto it = entries_.find(key); it != entries_.end()) return it->second;
  if (auto_remap_ && parent_ && !is_private_key(key)) return parent_->find_entry(key);
  return nullptr;
}

std::shared_ptr<Blackboard::Entry> Blackboard::get_or_create_entry(std::string_view key) {
  if (!key.empty() && key.front() == '@') {
    Blackboard& r = root();
    if (&r != this) return r.get_or_create_entry(key.substr(1));
    key.remove_prefix(1);
  }
  if (auto it = entries_.find(key); it != entries_.end()) return it->second;
  std::shared_ptr<Entry> entry = auto_remap_ && parent_ && !is_private_key(key)
                                     ? parent_->get_or_create_entry(key)
                                     : new_entry();
  entries_.emplace(std::string(key), entry);
  return entry;
}

bool Blackboard::contains(std::string_view key) const {
  auto entry = find_entry(key);
  return entry && entry->value.has_value();
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& [k, v] : entries_) out.push_back(k);
  std::sort(out.begin(), out.end());
  return out;
}

// Node memory ---------------------------------------------------------------------------------
namespace detail {
namespace {
thread_local NodeArena* current_arena = nullptr;
constexpr std::size_t kNodeAlignment = __STDCPP_DEFAULT_NEW_ALIGNMENT__;
constexpr std::size_t kArenaChunk = 16384;
// Every node allocation starts with the arena it came from (null: the global heap), so
// operator delete knows whether to give the memory back.
struct alignas(kNodeAlignment) NodeHeader {
  NodeArena* arena;
};
constexpr std::size_t round_up(std::size_t bytes) {
  return (bytes + kNodeAlignment - 1) / kNodeAlignment * kNodeAlignment;
}
}  // namespace

void* NodeArena::allocate(std::size_t bytes) {
  bytes = round_up(bytes);
  if (bytes > left_) {
    const std::size_t size = std::max(bytes, kArenaChunk);
    chunks_.push_back(std::make_unique<std::byte[]>(size));
    next_ = chunks_.back().get();
    left_ = size;
  }
  void* out = next_;
  next_ += bytes;
  left_ -= bytes;
  return out;
}

NodeArenaScope::NodeArenaScope(NodeArena& arena) noexcept : previous_(current_arena) {
  current_arena = &arena;
}
NodeArenaScope::~NodeArenaScope() {
  current_arena = previous_;
}
}  // namespace detail

void* detail::allocate_node_memory(std::size_t bytes) {
  const std::size_t total = sizeof(NodeHeader) + bytes;
  NodeArena* arena = current_arena;
  void* block = arena != nullptr ? arena->allocate(total) : ::operator new(total);
  auto* header = ::new (block) NodeHeader{arena};
  return header + 1;
}

void detail::release_node_memory(void* pointer) noexcept {
  if (pointer == nullptr) return;
  NodeHeader* header = static_cast<NodeHeader*>(pointer) - 1;
  // Arena memory is released with its arena (after all its nodes).
  if (header->arena == nullptr) ::operator delete(header);  // unsized: see node.hpp
}

void* TreeNode::operator new(std::size_t size) {
  return detail::allocate_node_memory(size);
}

void TreeNode::operator delete(void* pointer, std::size_t /*size*/) noexcept {
  detail::release_node_memory(pointer);
}

void* TreeNode::operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (...) {
    return nullptr;
  }
}

void TreeNode::operator delete(void* pointer, const std::nothrow_t&) noexcept {
  detail::release_node_memory(pointer);
}

// ---------------------------------------------------------------------------------------------
TreeNode::TreeNode(NodeConfig config) : info_(std::make_unique<detail::NodeInfo>()) {
  info_->ports = std::move(config.ports);
  port_data_ = info_->ports.data();
  port_count_ = static_cast<std::uint32_t>(info_->ports.size());
  info_->name = std::move(config.name);
  info_->type_id = std::move(config.type_id);
  info_->blackboard = std::move(config.blackboard);
  info_->line = config.line;
  if (info_->name.empty()) info_->name = info_->type_id;
}

TreeNode::~TreeNode() = default;

void TreeNode::set_conditions(std::unique_ptr<NodeConditions> conditions) noexcept {
  info_->conditions = std::move(conditions);
  has_conditions_ = info_->conditions != nullptr;
}

namespace {
/// Runs one condition script; a script error names the node and the attribute.
template <class Fn>
auto run_condition(const TreeNode& node, const char* attribute, Script& script, Fn&& fn) {
  try {
    return fn(script);
  } catch (const ScriptRuntimeError& e) {
    throw ScriptRuntimeError("node '" + node.path() + "' (" + node.type_id() + "), " + attribute +
                             "=\"" + script.code() + "\": " + e.what());
  }
}
bool condition_true(const TreeNode& node, const char* attribute, std::optional<Script>& s) {
  return run_condition(node, attribute, *s, [](Script& x) { return x.evaluate_bool(); });
}
void run_script(const TreeNode& node, const char* attribute, std::optional<Script>& s) {
  if (s) run_condition(node, attribute, *s, [](Script& x) { return x.evaluate(); });
}
}  // namespace

Status TreeNode::execute_tick_with_conditions() {
  NodeConditions& c = *info_->conditions;
  std::optional<Status> pre;
  // As BT.CPP: _failureIf, _successIf, _skipIf and _while are checked (in this order, the
  // first that applies wins) only when the node starts; a RUNNING node checks only _while.
  if (status_ == Status::Idle) {
    if (c.failure_if && condition_true(*this, "_failureIf", c.failure_if)) {
      pre = Status::Failure;
    } else if (c.success_if && condition_true(*this, "_successIf", c.success_if)) {
      pre = Status::Success;
    } else if (c.skip_if && condition_true(*this, "_skipIf", c.skip_if)) {
      pre = Status::Skipped;
    } else if (c.while_true && !condition_true(*this, "_while", c.while_true)) {
      pre = Status::Skipped;
    }
  } else if (status_ == Status::Running && c.while_true &&
             !condition_true(*this, "_while", c.while_true)) {
    halt_node();
    pre = Status::Skipped;
  }
  Status result = Status::Idle;
  if (pre) {
    result = *pre;
  } else {
    result = tick();
    if (result == Status::Idle) throw_idle_returned();
  }
  if (result == Status::Success) run_script(*this, "_onSuccess", c.on_success);
  if (result == Status::Failure) run_script(*this, "_onFailure", c.on_failure);
  if (is_completed(result)) run_script(*this, "_post", c.post);
  if (result != Status::Skipped) set_status(result);
  return result;
}

void TreeNode::run_on_halted() {
  run_script(*this, "_onHalted", info_->conditions->on_halted);
}

std::optional<Script>* NodeConditions::slot(std::string_view attribute) noexcept {
  if (attribute == "_failureIf") return &failure_if;
  if (attribute == "_successIf") return &success_if;
  if (attribute == "_skipIf") return &skip_if;
  if (attribute == "_while") return &while_true;
  if (attribute == "_onSuccess") return &on_success;
  if (attribute == "_onFailure") return &on_failure;
  if (attribute == "_post") return &post;
  if (attribute == "_onHalted") return &on_halted;
  return nullptr;
}

const PortBinding* TreeNode::port(std::string_view port_name) const noexcept {
  for (const PortBinding& b : info_->ports) {
    if (b.name == port_name) return &b;
  }
  return nullptr;
}

void TreeNode::notify(Status next) noexcept {
  const TreeContext& ctx = *info_->context;
  ctx.observer->on_status_change(StatusChange{ctx.tick, this, path(), name(), status_, next});
}

void TreeNode::throw_idle_returned() const {
  throw std::logic_error("node '" + path() + "' (" + type_id() + ") returned IDLE from tick()");
}

void TreeNode::throw_missing_input(std::string_view port_name) const {
  throw std::runtime_error("node '" + path() + "' (" + type_id() + "): input port '" +
                           std::string(port_name) + "' has no usable value");
}

// ---------------------------------------------------------------------------------------------
void RecordingObserver::on_status_change(const StatusChange& c) {
  events_.push_back(Event{c.tick, std::string(c.path), std::string(c.name), c.from, c.to});
}

std::vector<std::string> RecordingObserver::lines() const {
  std::vector<std::string> out;
  out.reserve(events_.size());
  for (const Event& e : events_) {
    out.push_back(std::to_string(e.tick) + " " + e.path + " " + std::string(to_string(e.from)) +
                  "->" + std::string(to_string(e.to)));
  }
  return out;
}

void JsonLinesObserver::on_status_change(const StatusChange& c) {
  nlohmann::ordered_json j;
  j["tick"] = c.tick;
  j["uid"] = c.node != nullptr ? c.node->uid() : 0U;
  j["path"] = std::string(c.path);
  j["name"] = std::string(c.name);
  j["from"] = std::string(to_string(c.from));
  j["to"] = std::string(to_string(c.to));
  *out_ << j.dump() << '\n';
}

// ---------------------------------------------------------------------------------------------
LoadError::LoadError(std::string source, int line, std::string element, const std::string& message)
    : std::runtime_error(source + ":" + std::to_string(line) + ": " +
                         (element.empty() ? std::string() : "<" + element + ">: ") + message),
      source_(std::move(source)),
      line_(line),
      element_(std::move(element)) {}

std::optional<std::string_view> NodeSpec::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return std::string_view(v);
  }
  return std::nullopt;
}

}  // namespace linecrew::bt
