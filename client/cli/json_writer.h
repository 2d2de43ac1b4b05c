// JsonWriter: builds one compact JSON text (objects, arrays, strings, numbers, booleans, null).
// The CLI commands use it for --json output, which integration tests and scripts parse.
#ifndef PLACEGRAPH_CLIENT_CLI_JSON_WRITER_H_
#define PLACEGRAPH_CLIENT_CLI_JSON_WRITER_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace placegraph::cli {

// Writes JSON text in call order. Structure errors (a value where a key is due, EndArray closing
// an object, reading str() before the root value is complete) are programmer errors and assert.
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // The key of the next member; only inside an object.
  JsonWriter& Key(std::string_view key);

  // Escapes quote, backslash and control characters; each byte of malformed UTF-8 becomes the
  // lone surrogate \udcXX (XX the byte, as Python's surrogateescape), so the output always parses
  // and distinct byte strings stay distinct.
  JsonWriter& String(std::string_view value);
  JsonWriter& Int(int64_t value);
  JsonWriter& Uint(uint64_t value);
  // Shortest text that reads back to the same double; NaN and infinities become null (JSON has
  // no such numbers).
  JsonWriter& Double(double value);
  // The same text with ".0" added when it reads as an integer ("2.0", not "2"), for readers that
  // type numbers by their text (nlohmann/json, so Nav2's graph loader, keeps 2 as an integer).
  JsonWriter& Real(double value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  // Key(key) followed by the value, for the common case of one member.
  JsonWriter& Field(std::string_view key, std::string_view value) { return Key(key).String(value); }
  JsonWriter& Field(std::string_view key, const char* value) { return Key(key).String(value); }
  JsonWriter& Field(std::string_view key, const std::string& value) {
    return Key(key).String(value);
  }
  JsonWriter& Field(std::string_view key, int value) { return Key(key).Int(value); }
  JsonWriter& Field(std::string_view key, int64_t value) { return Key(key).Int(value); }
  JsonWriter& Field(std::string_view key, uint64_t value) { return Key(key).Uint(value); }
  JsonWriter& Field(std::string_view key, uint32_t value) { return Key(key).Uint(value); }
  JsonWriter& Field(std::string_view key, double value) { return Key(key).Double(value); }
  JsonWriter& Field(std::string_view key, bool value) { return Key(key).Bool(value); }

  // The finished text; the root value must be complete.
  const std::string& str() const;

 private:
  struct Level {
    bool is_object = false;
    bool has_members = false;
    bool key_pending = false;  // inside an object: a key was written, its value is due
  };
  void AppendShortest(double value);  // the shortest text that reads back to `value`
  // Writes the separator a new value needs and checks that a value may come here.
  void BeginValue();
  void AppendEscaped(std::string_view value);

  std::string text_;
  std::vector<Level> stack_;  // open objects and arrays, innermost last
};

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_JSON_WRITER_H_
