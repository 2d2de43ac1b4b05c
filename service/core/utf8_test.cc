#include "service/core/utf8.h"

#include <gtest/gtest.h>

namespace placegraph::core {
namespace {

TEST(DecodeUtf8, ReadsOneCodePointOfEachLength) {
  EXPECT_EQ(DecodeUtf8("a").value, U'a');
  EXPECT_EQ(DecodeUtf8("\xC3\xA9").value, U'\u00E9');
  EXPECT_EQ(DecodeUtf8("\xE2\x82\xAC").length, 3u);
  EXPECT_EQ(DecodeUtf8("\xF0\x9F\xA4\x96").value, U'\U0001F916');
}

TEST(DecodeUtf8, RefusesMalformedSequences) {
  for (std::string_view bad : {"\xFF", "\x80", "\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80",
                               "\xF4\x90\x80\x80", "\xC3", "\xE2\x82"}) {
    EXPECT_EQ(DecodeUtf8(bad).length, 0u) << bad.size();
  }
}

TEST(IsControlCodePoint, CoversC0DelC1AndBidiOverrides) {
  for (char32_t c : {U'\0', U'\n', U'\x1b', U'\x7f', U'\u0085', U'\u202E', U'\u2066', U'\uFEFF'}) {
    EXPECT_TRUE(IsControlCodePoint(c)) << static_cast<uint32_t>(c);
  }
  for (char32_t c : {U' ', U'a', U'~', U'\u00E9', U'\u4E2D'}) EXPECT_FALSE(IsControlCodePoint(c));
}

TEST(EscapeText, EscapesControlAndMalformedBytesAndBackslash) {
  EXPECT_EQ(EscapeText("r1"), "r1");
  EXPECT_EQ(EscapeText("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(EscapeText("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(EscapeText(std::string_view("m1\0evil", 7)), "m1\\x00evil");
  EXPECT_EQ(EscapeText("\xFF"), "\\xff");
  EXPECT_EQ(EscapeText("\xE2\x80\xAE"), "\\xe2\\x80\\xae");  // U+202E
  EXPECT_EQ(EscapeText("a\\b"), "a\\\\b");
}

TEST(EscapeText, DistinctTextsStayDistinct) {
  // The escaped form of a byte and the text that spells its escape differ.
  EXPECT_NE(EscapeText("\xFF"), EscapeText("\\xff"));
  EXPECT_NE(EscapeText("\xFE"), EscapeText("\xFF"));
  EXPECT_NE(EscapeText("\xC3\xBF"), EscapeText("\xFF"));  // U+00FF is not the byte 0xFF
}

}  // namespace
}  // namespace placegraph::core
