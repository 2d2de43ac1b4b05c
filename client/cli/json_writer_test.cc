#include "client/cli/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace placegraph::cli {
namespace {

std::string EscapedString(std::string_view value) { return JsonWriter().String(value).str(); }

// Decodes a JSON string literal holding only ASCII escapes, as a reader of our output would;
// returns "<invalid>" on anything JSON forbids (raw control character, unknown escape).
std::string DecodeAsciiJsonString(const std::string& text) {
  if (text.size() < 2 || text.front() != '"' || text.back() != '"') return "<invalid>";
  std::string decoded;
  for (size_t i = 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) < 0x20 || c == '"') return "<invalid>";
    if (c != '\\') {
      decoded += c;
      continue;
    }
    const char e = text[++i];
    switch (e) {
      case '"':
      case '\\':
      case '/': decoded += e; break;
      case 'b': decoded += '\b'; break;
      case 'f': decoded += '\f'; break;
      case 'n': decoded += '\n'; break;
      case 'r': decoded += '\r'; break;
      case 't': decoded += '\t'; break;
      case 'u':
        decoded += static_cast<char>(std::stoi(text.substr(i + 1, 4), nullptr, 16));
        i += 4;
        break;
      default: return "<invalid>";
    }
  }
  return decoded;
}

TEST(JsonWriter, EmptyObjectAndArray) {
  EXPECT_EQ(JsonWriter().BeginObject().EndObject().str(), "{}");
  EXPECT_EQ(JsonWriter().BeginArray().EndArray().str(), "[]");
}

TEST(JsonWriter, MembersAreSeparatedByCommas) {
  JsonWriter json;
  json.BeginObject().Field("a", 1).Field("b", "two").Field("c", true).Key("d").Null().EndObject();
  EXPECT_EQ(json.str(), R"({"a":1,"b":"two","c":true,"d":null})");
}

TEST(JsonWriter, NestedArraysAndObjects) {
  JsonWriter json;
  json.BeginObject().Key("robots").BeginArray();
  json.BeginObject()
      .Field("robot_id", "r1")
      .Key("ids")
      .BeginArray()
      .Uint(1)
      .Uint(2)
      .EndArray()
      .EndObject();
  json.BeginObject().Field("robot_id", "r2").Key("ids").BeginArray().EndArray().EndObject();
  json.BeginArray().BeginArray().EndArray().EndArray();
  json.EndArray().Field("count", 2).EndObject();
  EXPECT_EQ(json.str(),
            R"({"robots":[{"robot_id":"r1","ids":[1,2]},{"robot_id":"r2","ids":[]},[[]]],)"
            R"("count":2})");
}

TEST(JsonWriter, EscapesQuoteAndBackslash) {
  EXPECT_EQ(EscapedString(R"(say "hi" \o/)"), R"("say \"hi\" \\o/")");
}

TEST(JsonWriter, EscapesControlCharacters) {
  EXPECT_EQ(EscapedString("a\nb\tc\rd\be\ff"), R"("a\nb\tc\rd\be\ff")");
  EXPECT_EQ(EscapedString(std::string("\x01\x1f\x7f", 3)), R"("\u0001\u001f\u007f")");
  EXPECT_EQ(EscapedString(std::string("nul\0here", 8)), R"("nul\u0000here")");
}

TEST(JsonWriter, EveryAsciiCharacterReadsBack) {
  std::string all;
  for (int c = 0; c < 0x80; ++c) all += static_cast<char>(c);
  EXPECT_EQ(DecodeAsciiJsonString(EscapedString(all)), all);
}

TEST(JsonWriter, KeysAreEscapedLikeStrings) {
  JsonWriter json;
  json.BeginObject().Field("we\"ird\n", 1).EndObject();
  EXPECT_EQ(json.str(), R"({"we\"ird\n":1})");
}

TEST(JsonWriter, ValidUtf8PassesThrough) {
  EXPECT_EQ(EscapedString("café Ω 漢 😀"), "\"café Ω 漢 😀\"");
}

TEST(JsonWriter, InvalidUtf8BytesBecomeLoneSurrogatesNamingTheByte) {
  EXPECT_EQ(EscapedString(std::string("a\xff") + "b"), R"("a\udcffb")");
  EXPECT_EQ(EscapedString("\xc3"), R"("\udcc3")");                      // truncated sequence
  EXPECT_EQ(EscapedString("\xc0\xaf"), R"("\udcc0\udcaf")");            // overlong '/'
  EXPECT_EQ(EscapedString("\xed\xa0\x80"), R"("\udced\udca0\udc80")");  // UTF-16 surrogate
}

TEST(JsonWriter, DistinctInvalidIdsStayDistinct) {
  EXPECT_NE(EscapedString("r\xfe"), EscapedString("r\xff"));
  EXPECT_NE(EscapedString("r\xff"), EscapedString("r\xc3\xbf"));  // the byte 0xFF is not U+00FF
}

TEST(JsonWriter, IntegersKeepEveryDigit) {
  JsonWriter json;
  json.BeginArray()
      .Uint(std::numeric_limits<uint64_t>::max())
      .Int(std::numeric_limits<int64_t>::min())
      .Int(0)
      .EndArray();
  EXPECT_EQ(json.str(), "[18446744073709551615,-9223372036854775808,0]");
}

TEST(JsonWriter, DoublesReadBackExactly) {
  for (double value : {0.1, -2.5, 1.0 / 3.0, 6.02214076e23, 5e-324, 1e300}) {
    const std::string text = JsonWriter().Double(value).str();
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
  }
  EXPECT_EQ(JsonWriter().Double(2.0).str(), "2");
  EXPECT_EQ(JsonWriter().Double(0.25).str(), "0.25");
}

TEST(JsonWriter, RealsAlwaysReadAsFloatingPoint) {
  EXPECT_EQ(JsonWriter().Real(2.0).str(), "2.0");
  EXPECT_EQ(JsonWriter().Real(-0.0).str(), "-0.0");
  EXPECT_EQ(JsonWriter().Real(0.25).str(), "0.25");
  EXPECT_EQ(JsonWriter().Real(1e300).str(), "1e+300");
  EXPECT_EQ(JsonWriter().BeginArray().Real(3).Real(4.5).EndArray().str(), "[3.0,4.5]");
  EXPECT_EQ(JsonWriter().Real(std::numeric_limits<double>::quiet_NaN()).str(), "null");
}

TEST(JsonWriter, NonFiniteDoublesBecomeNull) {
  JsonWriter json;
  json.BeginArray()
      .Double(std::numeric_limits<double>::quiet_NaN())
      .Double(std::numeric_limits<double>::infinity())
      .Double(-std::numeric_limits<double>::infinity())
      .EndArray();
  EXPECT_EQ(json.str(), "[null,null,null]");
}

TEST(JsonWriter, ScalarCanBeTheRoot) {
  EXPECT_EQ(JsonWriter().Bool(false).str(), "false");
  EXPECT_EQ(JsonWriter().Int(-3).str(), "-3");
}

#ifndef NDEBUG
TEST(JsonWriterDeathTest, ValueWithoutKeyInsideObjectAsserts) {
  EXPECT_DEATH(JsonWriter().BeginObject().Int(1), "Key");
}

TEST(JsonWriterDeathTest, UnfinishedTextAsserts) {
  EXPECT_DEATH((void)JsonWriter().BeginArray().str(), "not complete");
}
#endif

}  // namespace
}  // namespace placegraph::cli
