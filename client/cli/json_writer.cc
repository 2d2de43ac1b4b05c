#include "client/cli/json_writer.h"

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>

#include "service/core/utf8.h"

namespace placegraph::cli {


void JsonWriter::BeginValue() {
  assert(!(stack_.empty() && !text_.empty()) && "the root value is already complete");
  if (stack_.empty()) return;
  Level& level = stack_.back();
  if (level.is_object) {
    assert(level.key_pending && "a value inside an object needs a Key() first");
    level.key_pending = false;
    return;
  }
  if (level.has_members) text_ += ',';
  level.has_members = true;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  assert(!stack_.empty() && stack_.back().is_object && "Key() outside an object");
  Level& level = stack_.back();
  assert(!level.key_pending && "two keys in a row");
  if (level.has_members) text_ += ',';
  level.has_members = true;
  level.key_pending = true;
  text_ += '"';
  AppendEscaped(key);
  text_ += "\":";
  return *this;
}

JsonWriter& JsonWriter::BeginObject() {
  BeginValue();
  text_ += '{';
  stack_.push_back({.is_object = true});
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  assert(!stack_.empty() && stack_.back().is_object && "EndObject() without an open object");
  assert(!stack_.back().key_pending && "a key without a value");
  stack_.pop_back();
  text_ += '}';
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  BeginValue();
  text_ += '[';
  stack_.push_back({.is_object = false});
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  assert(!stack_.empty() && !stack_.back().is_object && "EndArray() without an open array");
  stack_.pop_back();
  text_ += ']';
  return *this;
}

void JsonWriter::AppendEscaped(std::string_view value) {
  static constexpr char kHex[] = "0123456789abcdef";
  size_t i = 0;
  while (i < value.size()) {
    const auto c = static_cast<unsigned char>(value[i]);
    if (c >= 0x80) {
      const size_t length = core::DecodeUtf8(value.substr(i)).length;
      if (length == 0) {
        // A lone low surrogate U+DC80..U+DCFF per byte (Python's "surrogateescape"): no UTF-8
        // text holds one, so two ids that differ in such bytes stay two ids.
        text_ += "\\udc";
        text_ += kHex[c >> 4];
        text_ += kHex[c & 0xF];
        ++i;
      } else {
        text_.append(value.substr(i, length));
        i += length;
      }
      continue;
    }
    switch (c) {
      case '"': text_ += "\\\""; break;
      case '\\': text_ += "\\\\"; break;
      case '\b': text_ += "\\b"; break;
      case '\f': text_ += "\\f"; break;
      case '\n': text_ += "\\n"; break;
      case '\r': text_ += "\\r"; break;
      case '\t': text_ += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7F) {
          text_ += "\\u00";
          text_ += kHex[c >> 4];
          text_ += kHex[c & 0xF];
        } else {
          text_ += static_cast<char>(c);
        }
    }
    ++i;
  }
}

JsonWriter& JsonWriter::String(std::string_view value) {
  BeginValue();
  text_ += '"';
  AppendEscaped(value);
  text_ += '"';
  return *this;
}

JsonWriter& JsonWriter::Int(int64_t value) {
  BeginValue();
  text_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::Uint(uint64_t value) {
  BeginValue();
  text_ += std::to_string(value);
  return *this;
}

void JsonWriter::AppendShortest(double value) {
  std::array<char, 32> buffer;
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  assert(error == std::errc());
  (void)error;
  text_.append(buffer.data(), end);
}

JsonWriter& JsonWriter::Double(double value) {
  if (!std::isfinite(value)) return Null();
  BeginValue();
  AppendShortest(value);
  return *this;
}

JsonWriter& JsonWriter::Real(double value) {
  if (!std::isfinite(value)) return Null();
  BeginValue();
  const size_t start = text_.size();
  AppendShortest(value);
  if (text_.find_first_of(".e", start) == std::string::npos) text_ += ".0";
  return *this;
}

JsonWriter& JsonWriter::Bool(bool value) {
  BeginValue();
  text_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Null() {
  BeginValue();
  text_ += "null";
  return *this;
}

const std::string& JsonWriter::str() const {
  assert(stack_.empty() && !text_.empty() && "the JSON value is not complete");
  return text_;
}

}  // namespace placegraph::cli
