// Loading rules: trees without ID, deep nesting, duplicate IDs, BTCPP_format, IDs shadowing
// node types, <TreeNodesModel> SubTree port defaults, and the XML reader itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bt_test_util.hpp"
#include "linecrew/bt/builder.hpp"
#include "linecrew/bt/factory.hpp"
#include "linecrew/bt/xml_loader.hpp"

namespace bt = linecrew::bt;
using bt::Status;

namespace {
/// The message of the LoadError `fn` throws ("" when it does not throw).
template <class Fn>
std::string load_error(Fn&& fn) {
  try {
    fn();
  } catch (const bt::LoadError& e) {
    return e.what();
  }
  return {};
}

std::string nested(int depth) {
  std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Deep">)";
  for (int i = 0; i < depth; ++i) xml += "<Sequence>";
  xml += "<AlwaysSuccess/>";
  for (int i = 0; i < depth; ++i) xml += "</Sequence>";
  return xml + "</BehaviorTree></root>";
}
}  // namespace

TEST(Loading, SingleTreeWithoutIdIsTheMainTree) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4">
      <BehaviorTree><Sequence><AlwaysSuccess/></Sequence></BehaviorTree>
      <TreeNodesModel><Action ID="Unused"/></TreeNodesModel></root>)");
  EXPECT_EQ(tree.tick_once(), Status::Success);
  EXPECT_EQ(tree.id(), "BehaviorTree_0");
  // A second anonymous document gets its own name; the first stays registered.
  EXPECT_EQ(factory.register_trees_from_text(
                R"(<root><BehaviorTree><AlwaysFailure/></BehaviorTree></root>)"),
            "BehaviorTree_1");
  EXPECT_EQ(factory.create_tree("BehaviorTree_0").tick_once(), Status::Success);
}

TEST(Loading, TreeWithoutIdNeedsToBeAlone) {
  bt::Factory factory;
  const std::string msg = load_error([&] {
    factory.create_tree_from_text(R"(<root BTCPP_format="4">
      <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
      <BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  });
  EXPECT_NE(msg.find("<text>:3: <BehaviorTree>: missing the ID attribute (only a document with "
                     "a single <BehaviorTree> may leave it out)"),
            std::string::npos)
      << msg;
}

TEST(Loading, NestingFarBeyondTinyxml2Limit) {
  bt::Factory factory;
  for (int depth : {255, 999}) {
    auto tree = factory.create_tree_from_text(nested(depth));
    EXPECT_EQ(tree.nodes().size(), static_cast<std::size_t>(depth) + 1);
    EXPECT_EQ(tree.tick_once(), Status::Success) << depth;
  }
  const std::string msg = load_error([&] { factory.create_tree_from_text(nested(1001)); });
  EXPECT_NE(msg.find("tree nested deeper than 1000 levels"), std::string::npos) << msg;
  const std::string xml_msg = load_error([&] { factory.create_tree_from_text(nested(1200)); });
  EXPECT_NE(xml_msg.find("malformed XML: elements nested deeper than 1100 levels"),
            std::string::npos)
      << xml_msg;
}

TEST(Loading, DuplicateTreeIdsAreRejectedWithTheReason) {
  bt::Factory factory;
  const std::string msg = load_error([&] {
    factory.register_trees_from_text(R"(<root BTCPP_format="4">
  <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree></root>)");
  });
  EXPECT_NE(msg.find("<text>:3: <BehaviorTree>: duplicate ID 'A' (first defined at line 2): "
                     "BT.CPP would silently keep the last one"),
            std::string::npos)
      << msg;
  // Across documents the later registration replaces the earlier one (as BT.CPP).
  factory.register_trees_from_text(
      R"(<root><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)");
  factory.register_trees_from_text(
      R"(<root><BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree></root>)");
  EXPECT_EQ(factory.create_tree("A").tick_once(), Status::Failure);
}

TEST(Loading, FormatVersion) {
  bt::Factory factory;
  EXPECT_EQ(factory
                .create_tree_from_text(
                    R"(<root><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>)")
                .tick_once(),
            Status::Success);
  const std::string v3 = load_error([&] {
    factory.create_tree_from_text(
        R"(<root BTCPP_format="3"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>)");
  });
  EXPECT_NE(v3.find("<root>: BTCPP_format=\"3\" is a BehaviorTree.CPP 3.x document"),
            std::string::npos)
      << v3;
  EXPECT_NE(v3.find("convert it to v4"), std::string::npos) << v3;
  const std::string v5 = load_error([&] {
    factory.create_tree_from_text(
        R"(<root BTCPP_format="5"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>)");
  });
  EXPECT_NE(v5.find("BTCPP_format=\"5\" is not supported (only 4)"), std::string::npos) << v5;
}

TEST(Loading, TreeIdMustNotShadowANodeType) {
  bt::Factory factory;
  const std::string tree = load_error([&] {
    factory.register_trees_from_text(
        R"(<root><BehaviorTree ID="Sequence"><AlwaysSuccess/></BehaviorTree></root>)");
  });
  EXPECT_NE(tree.find("<BehaviorTree>: the ID 'Sequence' is the name of a registered node type"),
            std::string::npos)
      << tree;
  factory.register_tree(bt::TreeBuilder("AlwaysSuccess").leaf("AlwaysFailure").spec());
  const std::string sub = load_error([&] {
    factory.create_tree_from_text(R"(<root main_tree_to_execute="M">
        <BehaviorTree ID="M"><SubTree ID="AlwaysSuccess"/></BehaviorTree></root>)");
  });
  EXPECT_NE(sub.find("<SubTree>: SubTree ID 'AlwaysSuccess' is the name of a registered node type"),
            std::string::npos)
      << sub;
}

// --- Issue item 8: <TreeNodesModel> port defaults -----------------------------------------------
TEST(Loading, SubtreeModelDefaultsApplyWhenTheInstanceDoesNotSetThePort) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetBlackboard value="depot" output_key="where"/>
      <SubTree ID="Copy" seen="{literal_out}"/>
      <SubTree ID="Copy" target="given" seen="{given_out}"/>
      <SubTree ID="Remapped" seen="{remapped_out}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Copy"><SetBlackboard value="{target}" output_key="seen"/></BehaviorTree>
  <BehaviorTree ID="Remapped"><SetBlackboard value="{target}" output_key="seen"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Copy">
      <input_port name="target" default="home">where to go</input_port>
      <output_port name="seen"/>
    </SubTree>
    <SubTree ID="Remapped">
      <input_port name="target" default="{where}"/>
      <output_port name="seen"/>
    </SubTree>
  </TreeNodesModel>
</root>)";
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(xml);
  EXPECT_EQ(tree.tick_once(), Status::Success);
  const auto bb = tree.root_blackboard();
  EXPECT_EQ(bb->get<std::string>("literal_out"), "home");    // the model's literal default
  EXPECT_EQ(bb->get<std::string>("given_out"), "given");     // the instance wins
  EXPECT_EQ(bb->get<std::string>("remapped_out"), "depot");  // a {key} default remaps
}

TEST(Loading, SubtreeModelPortWithoutDefaultMustBeSet) {
  bt::Factory factory;
  const std::string msg = load_error([&] {
    factory.create_tree_from_text(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Sub"/></BehaviorTree>
  <BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel><SubTree ID="Sub"><input_port name="goal"/></SubTree></TreeNodesModel>
</root>)");
  });
  EXPECT_NE(msg.find("<text>:2: <SubTree>: the <TreeNodesModel> of SubTree 'Sub' (<text>:4) "
                     "declares port 'goal' without a default, and this <SubTree> does not set it"),
            std::string::npos)
      << msg;
  // With _autoremap the model is not applied (as BT.CPP): the port resolves in the parent.
  EXPECT_NO_THROW(factory.create_tree_from_text(R"(<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Sub" _autoremap="true"/></BehaviorTree>
  <BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel><SubTree ID="Sub"><input_port name="goal"/></SubTree></TreeNodesModel>
</root>)"));
}

// --- The XML reader ------------------------------------------------------------------------------
TEST(XmlReader, AcceptsPrologCommentsCdataEntitiesAndBom) {
  const std::string xml =
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE root [ <!ELEMENT root ANY> ]>\n"
      "<!-- a comment -->\n"
      "<root BTCPP_format='4'>\n"
      "  <BehaviorTree ID=\"T\"><!-- inside -->\n"
      "    <Sequence name=\"a &lt;&amp;&gt; b &#65;&#x42; &quot;q&quot; &apos;\">\n"
      "      <![CDATA[ <not> an element ]]>\n"
      "      <?pi ignored?>\n"
      "      text &amp; more\n"
      "      <AlwaysSuccess/>\n"
      "    </Sequence>\n"
      "  </BehaviorTree>\n"
      "</root>\n<!-- trailing -->\n";
  const bt::TreeDocument doc = bt::parse_xml(xml);
  ASSERT_EQ(doc.trees.size(), 1U);
  EXPECT_EQ(doc.trees[0].root.attribute("name"), "a <&> b AB \"q\" '");
  EXPECT_EQ(doc.trees[0].root.line, 6);
  EXPECT_EQ(doc.trees[0].root.children.at(0).line, 10);
}

TEST(XmlReader, MalformedDocumentsNameTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<root>\n<BehaviorTree ID=\"T\">\n<Sequence>\n</BehaviorTree></root>",
       "<text>:4: malformed XML: </BehaviorTree> closes <Sequence>"},
      {"<root>\n<BehaviorTree ID=\"T\"><A x=\"1\" x=\"2\"/></BehaviorTree></root>",
       "<text>:2: malformed XML: duplicate attribute 'x' in <A>"},
      {"<root><BehaviorTree ID=\"T\"><A x=\"<\"/></BehaviorTree></root>",
       "malformed XML: '<' in an attribute value"},
      {"<root><BehaviorTree ID=\"T\"><A x=\"&nbsp;\"/></BehaviorTree></root>",
       "malformed XML: unknown entity '&nbsp;'"},
      {"<root><BehaviorTree ID=\"T\"><A x=\"&#0;\"/></BehaviorTree></root>",
       "malformed XML: invalid character reference '&#0;'"},
      {"<root/><root/>", "malformed XML: content after the document element"},
      {"<root>\n\n<BehaviorTree ID=\"T\">",
       "<text>:3: malformed XML: <BehaviorTree> is not closed"},
      {"", "malformed XML: expected the document element"},
      {"<root><!-- open", "malformed XML: unterminated comment"},
      {"<root a=1/>", "malformed XML: expected a quoted attribute value"},
      {"<root a=\"1\"b=\"2\"/>", "malformed XML: expected a space before an attribute of <root>"},
  };
  for (const auto& [xml, expected] : cases) {
    const std::string& document = xml;  // clang 14 cannot capture a structured binding
    const std::string msg = load_error([&] { bt::parse_xml(document); });
    EXPECT_NE(msg.find(expected), std::string::npos) << xml << "\n -> " << msg;
  }
}

TEST(XmlReader, DirectoryIsNamedAsSuch) {
  const std::string msg = load_error([] { bt::parse_xml_file(LINECREW_SOURCE_DIR); });
  EXPECT_NE(msg.find("is a directory, not a tree file"), std::string::npos) << msg;
}
