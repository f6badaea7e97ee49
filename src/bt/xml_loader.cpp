// BT.CPP v4 XML -> TreeDocument (the dialect and every rule: docs/bt.md, section 5).
#include "linecrew/bt/xml_loader.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "xml_reader.hpp"

namespace linecrew::bt {

namespace {
/// XML element depth accepted (document element and <BehaviorTree> included). The factory
/// limits node nesting separately (kMaxTreeDepth in factory.cpp).
constexpr std::size_t kMaxXmlDepth = 1100;

using detail::XmlElement;

bool is_generic(std::string_view element) {
  return element == "Action" || element == "Condition" || element == "Control" ||
         element == "Decorator" || element == "SubTree";
}

NodeSpec node_from(XmlElement&& e, const std::string& source) {
  NodeSpec s;
  s.element = std::move(e.name);
  s.line = e.line;
  const bool generic = is_generic(s.element);
  if (generic) {
    const std::string* id = e.attribute("ID");
    if (id == nullptr || id->empty()) {
      throw LoadError(source, s.line, s.element, "missing the ID attribute");
    }
    s.type_id = *id;
    s.subtree = s.element == "SubTree";
  } else {
    s.type_id = s.element;
  }
  for (auto& [key, value] : e.attributes) {
    if (generic && key == "ID") continue;
    s.attributes.emplace_back(std::move(key), std::move(value));
  }
  s.children.reserve(e.children.size());
  for (XmlElement& c : e.children) s.children.push_back(node_from(std::move(c), source));
  return s;
}

void check_format(const XmlElement& root, const std::string& source) {
  const std::string* format = root.attribute("BTCPP_format");
  if (format == nullptr || *format == "4") return;  // absent: BT.CPP only warns
  if (*format == "3") {
    throw LoadError(source, root.line, "root",
                    "BTCPP_format=\"3\" is a BehaviorTree.CPP 3.x document: v4 renamed nodes "
                    "(SequenceStar -> SequenceWithMemory, ...), changed SubTree remapping and "
                    "reactive halting, so it would not run the same; convert it to v4 (BT.CPP "
                    "ships a converter) and set BTCPP_format=\"4\"");
  }
  throw LoadError(source, root.line, "root",
                  "BTCPP_format=\"" + *format + "\" is not supported (only 4)");
}

/// <TreeNodesModel>: the ports of each <SubTree ID=...> (other models are documentation).
void read_models(const XmlElement& models, TreeDocument& doc) {
  for (const XmlElement& m : models.children) {
    if (m.name != "SubTree") continue;
    const std::string* id = m.attribute("ID");
    if (id == nullptr || id->empty()) {
      throw LoadError(doc.source, m.line, "SubTree", "a model needs an ID attribute");
    }
    SubtreeModel model;
    model.source = doc.source;
    model.line = m.line;
    for (const XmlElement& p : m.children) {
      ModelPort port;
      if (p.name == "input_port") {
        port.direction = PortDirection::Input;
      } else if (p.name == "output_port") {
        port.direction = PortDirection::Output;
      } else if (p.name == "inout_port") {
        port.direction = PortDirection::InOut;
      } else {
        continue;  // e.g. <MetadataFields>
      }
      const std::string* name = p.attribute("name");
      if (name == nullptr || name->empty()) {
        throw LoadError(doc.source, p.line, p.name, "a model port needs a name attribute");
      }
      port.name = *name;
      if (const std::string* def = p.attribute("default")) port.default_value = *def;
      model.ports.push_back(std::move(port));
    }
    doc.subtree_models.insert_or_assign(*id, std::move(model));
  }
}

TreeSpec tree_from(XmlElement&& e, const std::string& source) {
  TreeSpec tree;
  const std::string* id = e.attribute("ID");
  tree.id = id != nullptr ? *id : std::string();
  tree.source = source;
  tree.line = e.line;
  const std::string label = tree.id.empty() ? "the BehaviorTree" : "BehaviorTree '" + tree.id + "'";
  if (e.children.size() != 1) {
    throw LoadError(
        source, e.line, "BehaviorTree",
        label + " must have exactly one root node, got " + std::to_string(e.children.size()));
  }
  tree.root = node_from(std::move(e.children.front()), source);
  return tree;
}

/// Every <BehaviorTree>: IDs unique; only a document's single tree may have no ID.
void read_trees(std::vector<XmlElement>& elements, TreeDocument& doc) {
  std::map<std::string, int> first_line;
  std::size_t count = 0;
  for (const XmlElement& e : elements) count += e.name == "BehaviorTree" ? 1 : 0;
  for (XmlElement& e : elements) {
    if (e.name != "BehaviorTree") continue;
    const std::string* id = e.attribute("ID");
    if ((id == nullptr || id->empty()) && count > 1) {
      throw LoadError(doc.source, e.line, "BehaviorTree",
                      "missing the ID attribute (only a document with a single <BehaviorTree> "
                      "may leave it out)");
    }
    if (id != nullptr && !id->empty()) {
      auto [it, inserted] = first_line.emplace(*id, e.line);
      if (!inserted) {
        throw LoadError(doc.source, e.line, "BehaviorTree",
                        "duplicate ID '" + *id + "' (first defined at line " +
                            std::to_string(it->second) +
                            "): BT.CPP would silently keep the last one; give each tree its "
                            "own ID");
      }
    }
    doc.trees.push_back(tree_from(std::move(e), doc.source));
  }
}
}  // namespace

TreeDocument parse_xml(std::string_view text, std::string source) {
  TreeDocument doc;
  doc.source = std::move(source);
  XmlElement root;
  try {
    root = detail::parse_xml_document(text, kMaxXmlDepth);
  } catch (const detail::XmlSyntaxError& e) {
    throw LoadError(doc.source, e.line(), "", std::string("malformed XML: ") + e.what());
  }
  if (root.name != "root") {
    throw LoadError(doc.source, root.line, root.name,
                    "the document element must be <root BTCPP_format=\"4\">");
  }
  check_format(root, doc.source);
  if (const std::string* main = root.attribute("main_tree_to_execute")) doc.main_tree = *main;
  for (const XmlElement& e : root.children) {
    if (e.name == "TreeNodesModel") {
      read_models(e, doc);
    } else if (e.name != "BehaviorTree") {
      throw LoadError(doc.source, e.line, e.name,
                      e.name == "include" ? "<include> is not supported; load each file instead"
                                          : "expected <BehaviorTree> or <TreeNodesModel>");
    }
  }
  read_trees(root.children, doc);
  if (doc.trees.empty()) {
    throw LoadError(doc.source, root.line, "root", "no <BehaviorTree> in the document");
  }
  return doc;
}

TreeDocument parse_xml_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw LoadError(path.string(), 0, "", "is a directory, not a tree file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path.string(), 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_xml(text.str(), path.string());
}

}  // namespace linecrew::bt
