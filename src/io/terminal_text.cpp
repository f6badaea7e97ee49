// Escaping of text bound for terminals (see terminal_text.hpp).
#include "linecrew/io/terminal_text.hpp"

#include <cstdint>

#include "linecrew/io/utf8.hpp"

namespace linecrew::io {
namespace {

constexpr char kHex[] = "0123456789abcdef";

void append_byte_escape(std::string& out, unsigned char byte) {
  out += "\\x";
  out += kHex[byte >> 4];
  out += kHex[byte & 0xf];
}

void append_code_point_escape(std::string& out, std::uint32_t cp) {
  out += "\\u";
  for (int shift = 12; shift >= 0; shift -= 4) out += kHex[(cp >> shift) & 0xf];
}

bool terminal_control(std::uint32_t cp) {
  return (cp >= 0x80 && cp <= 0x9f) || (cp >= 0x202a && cp <= 0x202e) ||
         (cp >= 0x2066 && cp <= 0x2069);
}

}  // namespace

std::string terminal_safe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      out += static_cast<char>(byte);
      ++i;
    } else if (byte < 0x80) {
      if (byte == '\n') {
        out += "\\n";
      } else if (byte == '\r') {
        out += "\\r";
      } else if (byte == '\t') {
        out += "\\t";
      } else {
        append_byte_escape(out, byte);  // other C0 controls, DEL
      }
      ++i;
    } else {
      const Utf8Char c = decode_utf8(text, i);
      if (c.length == 0) {
        append_byte_escape(out, byte);
        ++i;
      } else {
        if (terminal_control(c.code_point)) {
          append_code_point_escape(out, c.code_point);
        } else {
          out.append(text.substr(i, c.length));
        }
        i += c.length;
      }
    }
  }
  return out;
}

}  // namespace linecrew::io
