#pragma once
// A small non-recursive XML reader for behavior-tree documents: elements, attributes, comments,
// processing instructions, CDATA, a DOCTYPE and the predefined / numeric entities. It exists
// because tinyxml2 stops at 100 levels of nesting; this one only stops at `max_depth`.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace linecrew::bt::detail {

/// One element with its attributes (document order) and child elements; text is dropped.
struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  int line = 0;

  /// The value of an attribute, or null.
  const std::string* attribute(std::string_view key) const noexcept {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

/// A syntax error at a 1-based line.
class XmlSyntaxError : public std::runtime_error {
 public:
  XmlSyntaxError(int line, const std::string& message) : std::runtime_error(message), line_(line) {}
  int line() const noexcept { return line_; }

 private:
  int line_;
};

/// Parses a whole document and returns its document element; throws XmlSyntaxError.
XmlElement parse_xml_document(std::string_view text, std::size_t max_depth);

}  // namespace linecrew::bt::detail
