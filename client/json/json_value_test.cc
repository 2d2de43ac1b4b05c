// The JSON reader on what a hand-edited or hostile file holds.
#include "client/json/json_value.h"

#include <string>

#include <gtest/gtest.h>

namespace placegraph::json {
namespace {

std::string Nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonValue, ParsesNestedArraysUpToTheDepthLimit) {
  const auto value = JsonValue::Parse(Nested(256));
  ASSERT_TRUE(value.has_value());
  EXPECT_EQ(value->type(), JsonValue::Type::kArray);
}

// placegraph-fuzz-json: 20,000 '[' overflowed the stack (tests/fuzz/regressions/json/).
TEST(JsonValue, RefusesNestingDeeperThanTheLimitInsteadOfOverflowingTheStack) {
  EXPECT_FALSE(JsonValue::Parse(Nested(257)).has_value());
  EXPECT_FALSE(JsonValue::Parse(std::string(200000, '[')).has_value());
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  EXPECT_FALSE(JsonValue::Parse(objects).has_value());
}

// strtod alone took these (placegraph-fuzz-observation-file): none is a JSON number.
TEST(JsonValue, RefusesWhatIsNoJsonNumber) {
  for (const char* text : {"nan", "inf", "-infinity", "+1", "0x10", "1.", ".5", "01", "1e", "1e999", "-"}) {
    EXPECT_FALSE(JsonValue::Parse(text).has_value()) << text;
  }
  for (const char* text : {"0", "-0", "1.5", "-2.5e3", "1E+2", "1e-2"}) {
    EXPECT_TRUE(JsonValue::Parse(text).has_value()) << text;
  }
}

TEST(JsonValue, RefusesAUnicodeEscapeWithoutFourHexDigits) {
  EXPECT_FALSE(JsonValue::Parse(R"("\u00zz")").has_value());
  ASSERT_TRUE(JsonValue::Parse(R"("\u00e9")").has_value());
  EXPECT_EQ(JsonValue::Parse(R"("\u00e9")")->string(), "\xc3\xa9");
}

// placegraph-fuzz-observation-file: an observation of robot "ro\xf2bot-1", written by the CLI's
// JSON writer as "ro\udcf2bot-1", read back as another id (tests/fuzz/regressions/).
TEST(JsonValue, ALoneSurrogateEscapeIsTheByteTheWriterEscaped) {
  ASSERT_TRUE(JsonValue::Parse(R"("ro\udcf2bot")").has_value());
  EXPECT_EQ(JsonValue::Parse(R"("ro\udcf2bot")")->string(), "ro\xf2" "bot");
  EXPECT_EQ(JsonValue::Parse(R"("\udc80\udcff")")->string(), "\x80\xff");
}

TEST(JsonValue, ASurrogatePairIsOneCodePoint) {
  ASSERT_TRUE(JsonValue::Parse(R"("\ud83d\ude00")").has_value());
  EXPECT_EQ(JsonValue::Parse(R"("\ud83d\ude00")")->string(), "\xf0\x9f\x98\x80");  // U+1F600
}

TEST(JsonValue, ReadsMembersOfAnObject) {
  const auto value = JsonValue::Parse(R"({"a": [1, -2.5e3, true, null], "b": "x"})");
  ASSERT_TRUE(value.has_value());
  EXPECT_EQ((*value)["a"].size(), 4u);
  EXPECT_EQ((*value)["a"][1].number(), -2500.0);
  EXPECT_TRUE((*value)["a"][2].boolean());
  EXPECT_EQ((*value)["b"].string(), "x");
}

}  // namespace
}  // namespace placegraph::json
