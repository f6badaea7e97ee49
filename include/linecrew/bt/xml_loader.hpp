#pragma once
/// \file BT.CPP v4 XML -> TreeDocument (see docs/bt.md for the dialect).

#include <filesystem>
#include <string>
#include <string_view>

#include "linecrew/bt/load_error.hpp"
#include "linecrew/bt/tree_spec.hpp"

namespace linecrew::bt {

/// Parses `<root BTCPP_format="4">` text; throws LoadError on malformed documents.
/// Node types are not checked here (that happens when a Factory instantiates the tree).
TreeDocument parse_xml(std::string_view text, std::string source = "<text>");
/// Reads and parses a file; throws LoadError (also when it cannot be read).
TreeDocument parse_xml_file(const std::filesystem::path& path);

}  // namespace linecrew::bt
