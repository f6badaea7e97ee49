// Non-recursive XML reader (see xml_reader.hpp).
#include "xml_reader.hpp"

#include <charconv>
#include <cstdint>

namespace linecrew::bt::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool is_name_start(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || c == '_' || c == ':' || u >= 0x80;
}

bool is_name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return is_name_start(c) || (u >= '0' && u <= '9') || c == '-' || c == '.';
}

/// Appends code point `cp` as UTF-8; false for code points XML does not allow.
bool append_utf8(std::string& out, std::uint32_t cp) {
  const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                       (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
  if (!allowed) return false;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return true;
}

class Reader {
 public:
  Reader(std::string_view text, std::size_t max_depth) : text_(text), max_depth_(max_depth) {}

  XmlElement document() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
    skip_misc(true);
    if (at_end() || peek() != '<') fail("expected the document element");
    XmlElement root = element_tree();
    skip_misc(false);
    if (!at_end()) fail("content after the document element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw XmlSyntaxError(line_, what); }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool starts(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  void skip_spaces() {
    while (!at_end() && is_space(peek())) advance();
  }
  /// Skips up to and including `terminator`; fails with `what` when it is missing.
  void skip_past(std::string_view terminator, const char* what) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) fail(what);
    advance(end + terminator.size() - pos_);
  }

  /// Comments, processing instructions, whitespace (and, before the root, one DOCTYPE).
  void skip_misc(bool prolog) {
    for (;;) {
      skip_spaces();
      if (starts("<!--")) {
        skip_past("-->", "unterminated comment");
      } else if (starts("<?")) {
        skip_past("?>", "unterminated processing instruction");
      } else if (prolog && starts("<!DOCTYPE")) {
        skip_doctype();
      } else {
        return;
      }
    }
  }

  void skip_doctype() {
    int brackets = 0;
    while (!at_end()) {
      const char c = peek();
      advance();
      if (c == '[') ++brackets;
      if (c == ']') --brackets;
      if (c == '>' && brackets <= 0) return;
    }
    fail("unterminated DOCTYPE");
  }

  std::string name() {
    if (!is_name_start(peek())) fail("expected a name");
    const std::size_t start = pos_;
    while (!at_end() && is_name_char(peek())) advance();
    return std::string(text_.substr(start, pos_ - start));
  }

  /// `&...;` at pos_, appended decoded to `out`.
  void entity(std::string& out) {
    const std::size_t end = text_.find(';', pos_);
    if (end == std::string_view::npos || end - pos_ > 12) fail("unterminated entity reference");
    const std::string_view ref = text_.substr(pos_ + 1, end - pos_ - 1);
    if (ref == "lt") {
      out += '<';
    } else if (ref == "gt") {
      out += '>';
    } else if (ref == "amp") {
      out += '&';
    } else if (ref == "quot") {
      out += '"';
    } else if (ref == "apos") {
      out += '\'';
    } else if (ref.size() > 1 && ref.front() == '#') {
      const bool hex = ref[1] == 'x';
      const std::string_view digits = ref.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      auto [ptr, ec] =
          std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
      if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() ||
          !append_utf8(out, cp)) {
        fail("invalid character reference '&" + std::string(ref) + ";'");
      }
    } else {
      fail("unknown entity '&" + std::string(ref) + ";'");
    }
    advance(end + 1 - pos_);
  }

  std::string attribute_value() {
    const char quote = peek();
    if (quote != '"' && quote != '\'') fail("expected a quoted attribute value");
    advance();
    std::string value;
    for (;;) {
      if (at_end()) fail("unterminated attribute value");
      const char c = peek();
      if (c == quote) break;
      if (c == '<') fail("'<' in an attribute value");
      if (c == '&') {
        entity(value);
        continue;
      }
      if (c == '\r' && peek(1) == '\n') {  // line ends are normalised to \n
        advance();
        continue;
      }
      value += c;
      advance();
    }
    advance();
    return value;
  }

  /// Reads `<name attr="v" ...` up to `>` or `/>`; returns true when the element is empty.
  bool start_tag(XmlElement& e) {
    e.line = line_;
    advance();  // '<'
    e.name = name();
    for (;;) {
      const bool spaced = is_space(peek());
      skip_spaces();
      if (starts("/>")) {
        advance(2);
        return true;
      }
      if (peek() == '>') {
        advance();
        return false;
      }
      if (at_end()) fail("unterminated start tag <" + e.name + ">");
      if (!spaced) fail("expected a space before an attribute of <" + e.name + ">");
      std::string key = name();
      skip_spaces();
      if (peek() != '=') fail("expected '=' after attribute '" + key + "'");
      advance();
      skip_spaces();
      if (e.attribute(key) != nullptr)
        fail("duplicate attribute '" + key + "' in <" + e.name + ">");
      e.attributes.emplace_back(std::move(key), attribute_value());
    }
  }

  void end_tag(const std::string& open_name) {
    advance(2);  // "</"
    const std::string closing = name();
    skip_spaces();
    if (peek() != '>') fail("expected '>' in </" + closing + ">");
    advance();
    if (closing != open_name) fail("</" + closing + "> closes <" + open_name + ">");
  }

  /// Text between tags is not needed, but must be well-formed.
  void text() {
    while (!at_end() && peek() != '<') {
      if (peek() == '&') {
        std::string ignored;
        entity(ignored);
      } else {
        advance();
      }
    }
  }

  /// The element at pos_ with everything inside it, using an explicit stack.
  XmlElement element_tree() {
    std::vector<XmlElement> open;
    XmlElement first;
    if (start_tag(first)) return first;
    open.push_back(std::move(first));
    while (!open.empty()) {
      text();
      if (at_end()) fail("<" + open.back().name + "> is not closed");
      if (starts("</")) {
        end_tag(open.back().name);
        XmlElement done = std::move(open.back());
        open.pop_back();
        if (open.empty()) return done;
        open.back().children.push_back(std::move(done));
      } else if (starts("<!--")) {
        skip_past("-->", "unterminated comment");
      } else if (starts("<![CDATA[")) {
        skip_past("]]>", "unterminated CDATA section");
      } else if (starts("<?")) {
        skip_past("?>", "unterminated processing instruction");
      } else if (starts("<!")) {
        fail("unexpected markup declaration");
      } else {
        XmlElement child;
        if (start_tag(child)) {
          open.back().children.push_back(std::move(child));
        } else {
          if (open.size() >= max_depth_) {
            fail("elements nested deeper than " + std::to_string(max_depth_) + " levels");
          }
          open.push_back(std::move(child));
        }
      }
    }
    fail("unreachable");
  }

  std::string_view text_;
  std::size_t max_depth_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

XmlElement parse_xml_document(std::string_view text, std::size_t max_depth) {
  return Reader(text, max_depth).document();
}

}  // namespace linecrew::bt::detail
