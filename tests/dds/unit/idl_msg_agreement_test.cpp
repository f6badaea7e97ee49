// idl/linecrew_msgs.idl and the ROS 2 package ros2/linecrew_msgs describe the same messages:
// names, field types and field order, constants. Both files are parsed here (the subset of IDL
// and .msg they use), so a field added to one and not the other fails this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "linecrew/dds/topics.hpp"
#include "linecrew/dds/wire.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kSource = LINECREW_SOURCE_DIR;

struct Field {
  std::string type;  // in IDL spelling, e.g. "sequence<linecrew_msgs::msg::dds_::Vec3_,1>"
  std::string name;
  bool operator==(const Field&) const = default;
};
struct Constant {
  std::string type, name, value;
  bool operator==(const Constant&) const = default;
};
struct Message {
  std::vector<Field> fields;
  std::vector<Constant> constants;
};
using Messages = std::map<std::string, Message>;  // by ROS 2 name ("Beacon")

std::ostream& operator<<(std::ostream& out, const Field& f) {
  return out << f.type << " " << f.name;
}
std::ostream& operator<<(std::ostream& out, const Constant& c) {
  return out << c.type << " " << c.name << "=" << c.value;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- IDL: tokens, then modules / structs / consts ------------------------------------------
std::vector<std::string> idl_tokens(const std::string& text) {
  const std::string no_comments = std::regex_replace(text, std::regex("//[^\n]*"), "");
  std::vector<std::string> tokens;
  const std::regex token(R"([A-Za-z_][A-Za-z0-9_]*|::|@|[{}<>;,=]|[0-9]+)");
  for (auto it = std::sregex_iterator(no_comments.begin(), no_comments.end(), token);
       it != std::sregex_iterator(); ++it)
    tokens.push_back(it->str());
  return tokens;
}

class IdlParser {
 public:
  explicit IdlParser(std::vector<std::string> tokens) : t_(std::move(tokens)) {}

  Messages parse() {
    while (i_ < t_.size()) definition();
    return messages_;
  }

 private:
  const std::string& next() {
    if (i_ >= t_.size()) throw std::runtime_error("IDL: unexpected end");
    return t_[i_++];
  }
  void expect(const std::string& s) {
    if (next() != s)
      throw std::runtime_error("IDL: expected " + s + " near token " + std::to_string(i_));
  }
  std::string scope() const {
    std::string s;
    for (const auto& m : modules_) s += (s.empty() ? "" : "::") + m;
    return s;
  }
  // A type: a scoped name, or sequence<type[, bound]>.
  std::string type() {
    std::string name = next();
    if (name == "sequence") {
      expect("<");
      std::string inner = type();
      std::string bound;
      if (t_[i_] == ",") {
        ++i_;
        bound = "," + next();
      }
      expect(">");
      return "sequence<" + inner + bound + ">";
    }
    while (i_ < t_.size() && t_[i_] == "::") {
      ++i_;
      name += "::" + next();
    }
    return name;
  }
  void definition() {
    const std::string word = next();
    if (word == "}") {  // end of a module
      expect(";");
      modules_.pop_back();
    } else if (word == "module") {
      modules_.push_back(next());
      expect("{");
    } else if (word == "const") {
      Constant c;
      c.type = type();
      c.name = next();
      expect("=");
      c.value = next();
      expect(";");
      const std::string& module = modules_.back();
      const std::string suffix = "_Constants";
      if (module.size() <= suffix.size() || !module.ends_with(suffix))
        throw std::runtime_error("IDL: constant " + c.name + " outside a <Type>_Constants module");
      messages_[module.substr(0, module.size() - suffix.size())].constants.push_back(c);
    } else if (word == "struct") {
      structure();
    } else {
      throw std::runtime_error("IDL: unexpected " + word);
    }
  }
  void structure() {
    const std::string name = next();
    if (scope() != "linecrew_msgs::msg::dds_" || !name.ends_with("_"))
      throw std::runtime_error("IDL: struct " + scope() + "::" + name +
                               " is not named as ROS 2 maps it (pkg::msg::dds_::Name_)");
    Message& m = messages_[name.substr(0, name.size() - 1)];
    expect("{");
    while (t_[i_] != "}") {
      while (t_[i_] == "@") i_ += 2;  // annotations (@key): DDS only
      Field f;
      f.type = type();
      f.name = next();
      expect(";");
      m.fields.push_back(f);
    }
    ++i_;
    expect(";");
  }

  std::vector<std::string> t_;
  std::size_t i_ = 0;
  std::vector<std::string> modules_;
  Messages messages_;
};

// ---- .msg ------------------------------------------------------------------------------
std::string idl_type_of_msg(const std::string& msg_type) {
  static const std::map<std::string, std::string> primitives{
      {"float64", "double"}, {"float32", "float"}, {"bool", "boolean"}, {"string", "string"},
      {"uint8", "uint8"},    {"int8", "int8"},     {"int32", "int32"},  {"uint32", "uint32"},
      {"int64", "int64"},    {"uint64", "uint64"}, {"int16", "int16"},  {"uint16", "uint16"}};
  std::smatch m;
  if (std::regex_match(msg_type, m, std::regex(R"((.+)\[\])")))
    return "sequence<" + idl_type_of_msg(m[1]) + ">";
  if (std::regex_match(msg_type, m, std::regex(R"((.+)\[<=([0-9]+)\])")))
    return "sequence<" + idl_type_of_msg(m[1]) + "," + m[2].str() + ">";
  if (const auto p = primitives.find(msg_type); p != primitives.end()) return p->second;
  if (std::regex_match(msg_type, m, std::regex(R"(([a-z0-9_]+)/([A-Z][A-Za-z0-9]*))")))
    return m[1].str() + "::msg::dds_::" + m[2].str() + "_";
  if (std::regex_match(msg_type, std::regex("[A-Z][A-Za-z0-9]*")))
    return "linecrew_msgs::msg::dds_::" + msg_type + "_";
  throw std::runtime_error(".msg: unknown type " + msg_type);
}

Message parse_msg(const fs::path& path) {
  Message m;
  std::istringstream in(read(path));
  std::string line;
  const std::regex constant(R"(\s*(\S+)\s+([A-Z][A-Z0-9_]*)\s*=\s*(\S+)\s*)");
  const std::regex field(R"(\s*(\S+)\s+([a-z][a-z0-9_]*)\s*)");
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    if (std::all_of(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); }))
      continue;
    std::smatch s;
    if (std::regex_match(line, s, constant)) {
      m.constants.push_back({idl_type_of_msg(s[1]), s[2], s[3]});
    } else if (std::regex_match(line, s, field)) {
      m.fields.push_back({idl_type_of_msg(s[1]), s[2]});
    } else {
      throw std::runtime_error(path.string() + ": cannot read line: " + line);
    }
  }
  return m;
}

Messages parse_idl() {
  return IdlParser(idl_tokens(read(kSource / "idl" / "linecrew_msgs.idl"))).parse();
}

Messages parse_ros_package() {
  Messages messages;
  for (const auto& entry : fs::directory_iterator(kSource / "ros2" / "linecrew_msgs" / "msg"))
    if (entry.path().extension() == ".msg")
      messages[entry.path().stem().string()] = parse_msg(entry.path());
  return messages;
}

TEST(IdlMsgAgreement, SameMessagesFieldsAndConstants) {
  const Messages idl = parse_idl();
  const Messages ros = parse_ros_package();
  ASSERT_FALSE(idl.empty());
  std::vector<std::string> idl_names, ros_names;
  for (const auto& [name, m] : idl) idl_names.push_back(name);
  for (const auto& [name, m] : ros) ros_names.push_back(name);
  ASSERT_EQ(idl_names, ros_names);
  for (const auto& [name, m] : idl) {
    SCOPED_TRACE(name);
    const Message& r = ros.at(name);
    EXPECT_EQ(m.fields, r.fields);
    EXPECT_EQ(m.constants, r.constants);
  }
}

TEST(IdlMsgAgreement, RosPackageListsEveryMessage) {
  const std::string cmake = read(kSource / "ros2" / "linecrew_msgs" / "CMakeLists.txt");
  for (const auto& [name, m] : parse_ros_package())
    EXPECT_NE(cmake.find("\"msg/" + name + ".msg\""), std::string::npos) << name;
  const std::string package = read(kSource / "ros2" / "linecrew_msgs" / "package.xml");
  EXPECT_NE(package.find("<name>linecrew_msgs</name>"), std::string::npos);
  EXPECT_NE(package.find("rosidl_interface_packages"), std::string::npos);
}

TEST(IdlMsgAgreement, TopicsUseTheGeneratedTypesUnderRosNames) {
  const Messages idl = parse_idl();
  for (const auto& topic : linecrew::dds::kTopics) {
    SCOPED_TRACE(std::string(topic.dds_name));
    EXPECT_EQ(topic.dds_name.substr(0, 3), "rt/");
    EXPECT_EQ(topic.dds_name.substr(2), topic.ros_name);
    const std::string prefix = "linecrew_msgs::msg::dds_::";
    ASSERT_TRUE(topic.type_name.starts_with(prefix));
    std::string message(topic.type_name.substr(prefix.size()));
    message.pop_back();  // trailing '_'
    ASSERT_TRUE(idl.contains(message));
    if (!topic.key.empty()) {
      const auto& fields = idl.at(message).fields;
      EXPECT_TRUE(std::any_of(fields.begin(), fields.end(),
                              [&](const Field& f) { return f.name == topic.key; }));
    }
  }
}

template <typename T>
void expect_descriptor_matches_topic() {
  using linecrew::dds::WireOf;
  EXPECT_EQ(std::string(WireOf<T>::descriptor().m_typename),
            std::string(linecrew::dds::spec(WireOf<T>::topic).type_name));
}

TEST(IdlMsgAgreement, GeneratedDescriptorsCarryTheTopicTypeNames) {
  using namespace linecrew;
  expect_descriptor_matches_topic<agent::TaskQueue>();
  expect_descriptor_matches_topic<agent::PlannerBeacon>();
  expect_descriptor_matches_topic<agent::Beacon>();
  expect_descriptor_matches_topic<agent::TaskOutcome>();
  expect_descriptor_matches_topic<dds::CrewRequest>();
  expect_descriptor_matches_topic<dds::CrewReply>();
  expect_descriptor_matches_topic<dds::MissionStatus>();
}

}  // namespace
