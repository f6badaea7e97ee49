#pragma once
/// \file Decoding one UTF-8 sequence, for writers that must treat text character by character
/// (terminal escaping, XML character checks).

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace linecrew::io {

/// One decoded character: its code point and how many bytes it took; `length` 0 means the bytes
/// at that position are not well-formed UTF-8 (stray continuation byte, overlong form,
/// surrogate, beyond U+10FFFF, cut short).
struct Utf8Char {
  std::uint32_t code_point = 0;
  std::size_t length = 0;
};

/// The character starting at byte `at` of `text` (`at` < text.size()).
Utf8Char decode_utf8(std::string_view text, std::size_t at);

}  // namespace linecrew::io
