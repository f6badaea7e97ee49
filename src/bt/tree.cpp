// Tree: ownership, paths, ticking.
#include "linecrew/bt/tree.hpp"

#include <map>
#include <stdexcept>

#include "linecrew/bt/observer.hpp"
#include "node_arena.hpp"

namespace linecrew::bt {

Tree::Tree() : ctx_(std::make_unique<TreeContext>()) {}

void Tree::assign_paths(TreeNode& node) {
  // Node paths are unique: a name shared by several siblings gets "#<index>".
  const auto kids = node.children();
  std::map<std::string_view, int> counts;
  for (TreeNode* c : kids) ++counts[c->name()];
  for (std::size_t i = 0; i < kids.size(); ++i) {
    TreeNode& child = *kids[i];
    // (appends instead of operator+: GCC 12 emits a false -Wrestrict for the latter)
    child.info_->path.assign(node.info_->path);
    child.info_->path.push_back('/');
    child.info_->path.append(child.name());
    if (counts[child.name()] > 1) {
      child.info_->path.push_back('#');
      child.info_->path.append(std::to_string(i));
    }
    assign_paths(child);
  }
}

Tree::Tree(std::string id, std::vector<std::unique_ptr<TreeNode>> nodes,
           std::vector<Blackboard::Ptr> blackboards)
    : id_(std::move(id)),
      ctx_(std::make_unique<TreeContext>()),
      nodes_(std::move(nodes)),
      blackboards_(std::move(blackboards)) {
  std::uint32_t uid = 0;
  for (auto& node : nodes_) {
    node->info_->context = ctx_.get();
    node->info_->uid = uid++;
  }
  if (!nodes_.empty()) {
    TreeNode& root = *nodes_.front();
    root.info_->path.assign(id_);
    root.info_->path.push_back('/');
    root.info_->path.append(root.name());
    assign_paths(*nodes_.front());
  }
}

Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    // The old nodes go before the arena that may hold their memory.
    nodes_.clear();
    nodes_ = std::move(other.nodes_);
    blackboards_ = std::move(other.blackboards_);
    ctx_ = std::move(other.ctx_);
    id_ = std::move(other.id_);
    arena_ = std::move(other.arena_);
  }
  return *this;
}
Tree::~Tree() = default;

Status Tree::tick_once() {
  if (nodes_.empty()) throw std::logic_error("Tree::tick_once on an empty tree");
  ++ctx_->tick;
  TreeNode& root = *nodes_.front();
  const Status result = root.execute_tick();
  ctx_->last_root_status = result;
  // BT.CPP's tickRoot resets a finished root (only its own status: its children were reset by
  // the root itself), which re-arms "all children skipped" and un-latches a stateful root.
  if (is_completed(result)) root.set_status(Status::Idle);
  return result;
}

Status Tree::tick_while_running(std::uint64_t max_ticks) {
  Status s = root_status();
  for (std::uint64_t i = 0; i < max_ticks; ++i) {
    s = tick_once();
    if (s != Status::Running) break;
  }
  return s;
}

void Tree::halt() {
  if (!nodes_.empty()) nodes_.front()->halt_node();
  ctx_->last_root_status = Status::Idle;
}

Status Tree::root_status() const noexcept {
  return ctx_->last_root_status;
}

Blackboard::Ptr Tree::root_blackboard() const noexcept {
  return blackboards_.empty() ? nullptr : blackboards_.front();
}

TreeNode* Tree::find(std::string_view path) const noexcept {
  for (const auto& n : nodes_) {
    if (n->path() == path) return n.get();
  }
  return nullptr;
}

void Tree::set_observer(Observer* observer) noexcept {
  ctx_->observer = observer;
  // Each node tests its own flag on a status change, not the context (another cache line).
  for (auto& node : nodes_) node->observed_ = observer != nullptr;
}
Clock& Tree::clock() noexcept {
  return ctx_->clock;
}
std::uint64_t Tree::tick_count() const noexcept {
  return ctx_->tick;
}

}  // namespace linecrew::bt
