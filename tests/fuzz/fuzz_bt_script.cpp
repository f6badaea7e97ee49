// libFuzzer target: the scripting language. Any input is parsed; what parses is bound to a
// blackboard holding values of every kind and run a few times, as an action and as a
// condition. Parse and runtime errors are expected outcomes; crashes, hangs and sanitizer
// reports are not.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/script.hpp"

namespace bt = linecrew::bt;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view code(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const bt::ScriptAst> ast;
  try {
    ast = bt::parse_script(code);
  } catch (const bt::ScriptParseError& e) {
    if (e.offset() > size) __builtin_trap();  // an error must point into the script
    return 0;
  }
  auto root = bt::Blackboard::create();
  auto bb = bt::Blackboard::create(root);
  bb->set_auto_remap(true);
  bb->set("a", 1);
  bb->set("b", 2.5);
  bb->set("s", std::string("text"));
  bb->set("t", std::string("true"));
  bb->set("n", std::string("3"));
  bb->set("flag", false);
  bb->set("_private", std::int64_t{-7});
  auto enums = std::make_shared<bt::ScriptingEnums>(bt::ScriptingEnums{{"RED", 1}, {"GREEN", 2}});
  try {
    bt::Script script(ast, bb, enums);
    for (int i = 0; i < 3; ++i) {
      try {
        script.evaluate();
        script.evaluate_bool();
      } catch (const bt::ScriptRuntimeError&) {
        // wrong types, unset keys, ... : fine
      }
    }
  } catch (const bt::ScriptParseError&) {
    // an assignment to an enum is refused when binding
  }
  return 0;
}
