// TreeBuilder.
#include "linecrew/bt/builder.hpp"

#include <stdexcept>

namespace linecrew::bt {

TreeBuilder::TreeBuilder(std::string tree_id) : tree_id_(std::move(tree_id)) {}

NodeSpec& TreeBuilder::add(NodeSpec node, bool open) {
  if (roots_.empty()) {
    roots_.push_back(std::move(node));
    if (open) open_.push_back(0);
    return roots_.back();
  }
  if (open_.empty()) throw std::logic_error("TreeBuilder: a tree has a single root node");
  NodeSpec* parent = &roots_.front();
  for (std::size_t i = 1; i < open_.size(); ++i) parent = &parent->children[open_[i]];
  parent->children.push_back(std::move(node));
  if (open) open_.push_back(parent->children.size() - 1);
  return parent->children.back();
}

TreeBuilder& TreeBuilder::open(std::string type_id, Attributes attributes) {
  NodeSpec s;
  s.element = type_id;
  s.type_id = std::move(type_id);
  s.attributes = std::move(attributes);
  add(std::move(s), true);
  return *this;
}

TreeBuilder& TreeBuilder::leaf(std::string type_id, Attributes attributes) {
  NodeSpec s;
  s.element = type_id;
  s.type_id = std::move(type_id);
  s.attributes = std::move(attributes);
  add(std::move(s), false);
  return *this;
}

TreeBuilder& TreeBuilder::subtree(std::string tree_id, Attributes attributes) {
  NodeSpec s;
  s.element = "SubTree";
  s.type_id = std::move(tree_id);
  s.subtree = true;
  s.attributes = std::move(attributes);
  add(std::move(s), false);
  return *this;
}

TreeBuilder& TreeBuilder::close() {
  if (open_.empty()) throw std::logic_error("TreeBuilder: close() without open()");
  open_.pop_back();
  return *this;
}

TreeSpec TreeBuilder::spec() const {
  if (roots_.empty()) throw std::logic_error("TreeBuilder: empty tree");
  if (!open_.empty()) throw std::logic_error("TreeBuilder: open() without close()");
  TreeSpec t;
  t.id = tree_id_;
  t.root = roots_.front();
  t.source = "<builder:" + tree_id_ + ">";
  return t;
}

Tree TreeBuilder::build(const Factory& factory, Blackboard::Ptr blackboard) const {
  return factory.create_tree(spec(), std::move(blackboard));
}

}  // namespace linecrew::bt
