// UTF-8 decoding of one character (see utf8.hpp).
#include "linecrew/io/utf8.hpp"

namespace linecrew::io {

Utf8Char decode_utf8(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return {lead, 1};
  std::size_t length = 0;
  std::uint32_t cp = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // allowed range of the second byte (RFC 3629)
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
    cp = lead & 0x1fu;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    cp = lead & 0x0fu;
    if (lead == 0xe0) lo = 0xa0;  // no overlong forms
    if (lead == 0xed) hi = 0x9f;  // no surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    cp = lead & 0x07u;
    if (lead == 0xf0) lo = 0x90;
    if (lead == 0xf4) hi = 0x8f;  // nothing beyond U+10FFFF
  } else {
    return {};
  }
  if (at + length > text.size() || byte(1) < lo || byte(1) > hi) return {};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xc0) != 0x80) return {};
    cp = (cp << 6) | (byte(k) & 0x3fu);
  }
  return {cp, length};
}

}  // namespace linecrew::io
