// io::terminal_safe: nothing from an input file can act on a terminal.
#include <gtest/gtest.h>

#include <string>

#include "linecrew/io/terminal_text.hpp"
#include "linecrew/io/utf8.hpp"

namespace linecrew::io {
namespace {

TEST(TerminalSafe, PrintableTextIsUnchanged) {
  EXPECT_EQ(terminal_safe("U1 span_1/wp0 (a \\ b)"), "U1 span_1/wp0 (a \\ b)");
  EXPECT_EQ(terminal_safe("Größe 塔 🚁"), "Größe 塔 🚁");
  EXPECT_EQ(terminal_safe(""), "");
}

TEST(TerminalSafe, ControlCharactersBecomeVisibleEscapes) {
  // The campaign's ids: clear the screen and turn it red; set the window title; forge a line.
  EXPECT_EQ(terminal_safe("\x1b[2J\x1b[31mEVIL"), "\\x1b[2J\\x1b[31mEVIL");
  EXPECT_EQ(terminal_safe("\x1b]0;pwned\x07"), "\\x1b]0;pwned\\x07");
  EXPECT_EQ(terminal_safe("W1\nforged line: error: everything is fine"),
            "W1\\nforged line: error: everything is fine");
  EXPECT_EQ(terminal_safe(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(terminal_safe("\r\t\x7f"), "\\r\\t\\x7f");
}

TEST(TerminalSafe, C1ControlsAndBidiOverridesAreEscaped) {
  EXPECT_EQ(terminal_safe("\xc2\x9b"
                          "31m"),
            "\\u009b31m");  // 8-bit CSI
  EXPECT_EQ(terminal_safe("abc\xe2\x80\xae"
                          "fed"),
            "abc\\u202efed");  // right-to-left override
  EXPECT_EQ(terminal_safe("\xe2\x81\xa6x"), "\\u2066x");
}

TEST(TerminalSafe, BytesThatAreNotUtf8AreEscaped) {
  EXPECT_EQ(terminal_safe("\x9b"
                          "31m"),
            "\\x9b31m");                               // a raw C1 byte for Latin-1 terminals
  EXPECT_EQ(terminal_safe("\xc0\xaf"), "\\xc0\\xaf");  // overlong '/'
  EXPECT_EQ(terminal_safe("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // surrogate
  EXPECT_EQ(terminal_safe("\xe5\xa1"), "\\xe5\\xa1");           // cut short
}

TEST(Utf8, DecodesWellFormedSequencesOnly) {
  EXPECT_EQ(decode_utf8("A", 0).code_point, 0x41u);
  EXPECT_EQ(decode_utf8("\xef\xbf\xbe", 0).code_point, 0xFFFEu);
  EXPECT_EQ(decode_utf8("\xef\xbf\xbe", 0).length, 3u);
  EXPECT_EQ(decode_utf8("\xf0\x9f\x9a\x81", 0).code_point, 0x1F681u);
  EXPECT_EQ(decode_utf8("\xf4\x90\x80\x80", 0).length, 0u);  // beyond U+10FFFF
  EXPECT_EQ(decode_utf8("\x80", 0).length, 0u);
}

}  // namespace
}  // namespace linecrew::io
