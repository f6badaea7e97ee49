#pragma once
/// \file NodeArena: the memory of the nodes a Factory builds for one Tree (internal).

#include <cstddef>
#include <memory>
#include <vector>

namespace linecrew::bt::detail {

/// Bump allocator for one tree's nodes: consecutive allocations are adjacent (a tick then
/// walks nearby memory). Memory is never given back one node at a time; it is released with
/// the arena, which the Tree destroys after its nodes.
class NodeArena {
 public:
  /// `bytes` of memory aligned to __STDCPP_DEFAULT_NEW_ALIGNMENT__.
  void* allocate(std::size_t bytes);

 private:
  std::vector<std::unique_ptr<std::byte[]>> chunks_;
  std::byte* next_ = nullptr;
  std::size_t left_ = 0;
};

/// While alive, nodes created on this thread (TreeNode::operator new) come from `arena`.
class NodeArenaScope {
 public:
  explicit NodeArenaScope(NodeArena& arena) noexcept;
  ~NodeArenaScope();
  NodeArenaScope(const NodeArenaScope&) = delete;
  NodeArenaScope& operator=(const NodeArenaScope&) = delete;

 private:
  NodeArena* previous_;
};

}  // namespace linecrew::bt::detail
