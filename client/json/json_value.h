// A small JSON reader: the CLI reads observation files with it, and tests check the CLI's --json
// output with it the way a script would.
// Parse() returns nullopt on malformed input (and on arrays or objects nested over 256 deep, and
// numbers no double holds);
// lookups of missing members return a null value.
#ifndef PLACEGRAPH_CLIENT_JSON_JSON_VALUE_H_
#define PLACEGRAPH_CLIENT_JSON_JSON_VALUE_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace placegraph::json {

class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  static std::optional<JsonValue> Parse(std::string_view text);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  double number() const { return number_; }
  bool boolean() const { return bool_; }
  const std::string& string() const { return string_; }
  const std::vector<JsonValue>& array() const { return array_; }
  const std::map<std::string, JsonValue>& object() const { return object_; }
  size_t size() const { return type_ == Type::kArray ? array_.size() : object_.size(); }
  bool has(const std::string& key) const { return object_.count(key) > 0; }
  const JsonValue& operator[](const std::string& key) const;
  const JsonValue& operator[](size_t index) const;

 private:
  friend class JsonParser;
  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> array_;
  std::map<std::string, JsonValue> object_;
};

}  // namespace placegraph::json

#endif  // PLACEGRAPH_CLIENT_JSON_JSON_VALUE_H_
