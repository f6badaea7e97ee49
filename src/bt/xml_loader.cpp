// BT.CPP v4 XML -> TreeDocument, with tinyxml2.
#include "linecrew/bt/xml_loader.hpp"

#include <tinyxml2.h>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace linecrew::bt {

namespace {
constexpr int kMaxXmlDepth = 256;

bool is_generic(std::string_view element) {
  return element == "Action" || element == "Condition" || element == "Control" ||
         element == "Decorator" || element == "SubTree";
}

NodeSpec parse_node(const tinyxml2::XMLElement& e, const std::string& source, int depth) {
  NodeSpec s;
  s.element = e.Name();
  s.line = e.GetLineNum();
  if (depth > kMaxXmlDepth) throw LoadError(source, s.line, s.element, "nesting too deep");
  const bool generic = is_generic(s.element);
  if (generic) {
    const char* id = e.Attribute("ID");
    if (id == nullptr || *id == '\0') {
      throw LoadError(source, s.line, s.element, "missing the ID attribute");
    }
    s.type_id = id;
    s.subtree = s.element == "SubTree";
  } else {
    s.type_id = s.element;
  }
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (generic && std::strcmp(a->Name(), "ID") == 0) continue;
    s.attributes.emplace_back(a->Name(), a->Value());
  }
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c != nullptr;
       c = c->NextSiblingElement()) {
    s.children.push_back(parse_node(*c, source, depth + 1));
  }
  return s;
}
}  // namespace

TreeDocument parse_xml(std::string_view text, std::string source) {
  TreeDocument doc;
  doc.source = std::move(source);
  tinyxml2::XMLDocument xml;
  if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* err = xml.ErrorStr();
    throw LoadError(doc.source, xml.ErrorLineNum(), "",
                    std::string("malformed XML: ") + (err != nullptr ? err : "?"));
  }
  const tinyxml2::XMLElement* root = xml.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "root") != 0) {
    throw LoadError(doc.source, root != nullptr ? root->GetLineNum() : 1,
                    root != nullptr ? root->Name() : "",
                    "the document element must be <root BTCPP_format=\"4\">");
  }
  if (const char* format = root->Attribute("BTCPP_format");
      format != nullptr && std::strcmp(format, "4") != 0) {
    throw LoadError(doc.source, root->GetLineNum(), "root",
                    std::string("BTCPP_format=\"") + format + "\" is not supported (only 4)");
  }
  if (const char* main = root->Attribute("main_tree_to_execute")) doc.main_tree = main;
  std::set<std::string> ids;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const std::string_view name = e->Name();
    if (name == "TreeNodesModel") continue;
    if (name != "BehaviorTree") {
      throw LoadError(doc.source, e->GetLineNum(), std::string(name),
                      name == "include" ? "<include> is not supported; load each file instead"
                                        : "expected <BehaviorTree> or <TreeNodesModel>");
    }
    const char* id = e->Attribute("ID");
    if (id == nullptr || *id == '\0') {
      throw LoadError(doc.source, e->GetLineNum(), "BehaviorTree", "missing the ID attribute");
    }
    if (!ids.insert(id).second) {
      throw LoadError(doc.source, e->GetLineNum(), "BehaviorTree",
                      std::string("duplicate ID '") + id + "'");
    }
    const tinyxml2::XMLElement* first = e->FirstChildElement();
    if (first == nullptr || first->NextSiblingElement() != nullptr) {
      throw LoadError(doc.source, e->GetLineNum(), "BehaviorTree",
                      std::string("BehaviorTree '") + id + "' must have exactly one root node");
    }
    TreeSpec tree;
    tree.id = id;
    tree.source = doc.source;
    tree.line = e->GetLineNum();
    tree.root = parse_node(*first, doc.source, 0);
    doc.trees.push_back(std::move(tree));
  }
  if (doc.trees.empty()) {
    throw LoadError(doc.source, root->GetLineNum(), "root", "no <BehaviorTree> in the document");
  }
  return doc;
}

TreeDocument parse_xml_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path.string(), 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_xml(text.str(), path.string());
}

}  // namespace linecrew::bt
