#pragma once
/// \file ScriptingEnums: names for integer values, usable in scripts, Switch cases and integer
/// port literals (BT.CPP's registerScriptingEnum).

#include <functional>
#include <map>
#include <string>

namespace linecrew::bt {

/// Enum name -> value, registered on a Factory (Factory::register_scripting_enum) before the
/// trees that use it are created.
using ScriptingEnums = std::map<std::string, int, std::less<>>;

}  // namespace linecrew::bt
