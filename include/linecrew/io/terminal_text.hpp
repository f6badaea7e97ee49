#pragma once
/// \file Text for terminals: strings from input files (ids, names, paths, JSON keys) made safe
/// to print, so an id cannot clear the screen, recolour it or forge a line of output.

#include <string>
#include <string_view>

namespace linecrew::io {

/// `text` with everything a terminal would act on written as a visible escape: newline,
/// carriage return and tab as `\n`, `\r`, `\t`; other C0 controls and DEL as `\xHH` (ESC is
/// `\x1b`); C1 controls (U+0080–U+009F) and bidirectional overrides and isolates
/// (U+202A–U+202E, U+2066–U+2069) as `\uHHHH`; bytes that are not UTF-8 as `\xHH`. Printable
/// text, non-ASCII included, is unchanged; a backslash is left as is (readability over
/// unambiguity).
std::string terminal_safe(std::string_view text);

}  // namespace linecrew::io
