#include "client/json/json_value.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace placegraph::json {

// Arrays and objects nest at most this deep: each level is a stack frame, and a file of 200,000
// '[' overflowed the stack (found by placegraph-fuzz-json). Observation files nest 4 deep.
constexpr int kMaxDepth = 256;

class JsonParser {
 public:
  explicit JsonParser(std::string_view text) : text_(text) {}

  std::optional<JsonValue> ParseDocument() {
    auto v = ParseValue();
    SkipSpace();
    if (!v || pos_ != text_.size()) return std::nullopt;
    return v;
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool Consume(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool ConsumeWord(std::string_view w) {
    if (text_.substr(pos_, w.size()) != w) return false;
    pos_ += w.size();
    return true;
  }

  // The four hex digits after "\\u", consumed.
  std::optional<unsigned> Hex4() {
    if (pos_ + 4 > text_.size()) return std::nullopt;
    unsigned code = 0;
    for (size_t k = 0; k < 4; ++k) {
      const char c = text_[pos_ + k];
      if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
      code = code * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c | 0x20) - 'a' + 10);
    }
    pos_ += 4;
    return code;
  }

  static void AppendUtf8(unsigned code, std::string& out) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::optional<std::string> ParseString() {
    if (!Consume('"')) return std::nullopt;
    std::string out;
    while (pos_ < text_.size()) {
      char c = text_[pos_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) return std::nullopt;
      char e = text_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          std::optional<unsigned> code = Hex4();
          if (!code) return std::nullopt;
          if (*code >= 0xD800 && *code <= 0xDBFF && text_.substr(pos_, 2) == "\\u") {
            // A surrogate pair: one code point beyond U+FFFF.
            const size_t at = pos_;
            pos_ += 2;
            std::optional<unsigned> low = Hex4();
            if (low && *low >= 0xDC00 && *low <= 0xDFFF) {
              AppendUtf8(0x10000 + ((*code - 0xD800) << 10) + (*low - 0xDC00), out);
              break;
            }
            pos_ = at;
          }
          if (*code >= 0xDC80 && *code <= 0xDCFF) {
            // The CLI's JSON writer's way (Python's surrogateescape) to carry a byte that is not
            // UTF-8: back to that byte, so what it wrote reads back as it was.
            out += static_cast<char>(*code - 0xDC00);
            break;
          }
          AppendUtf8(*code, out);
          break;
        }
        default: return std::nullopt;
      }
    }
    return std::nullopt;
  }

  // One level deeper for the scope of a nested array or object.
  class Nesting {
   public:
    explicit Nesting(int& depth) : depth_(depth) { ++depth_; }
    ~Nesting() { --depth_; }
    bool too_deep() const { return depth_ > kMaxDepth; }

   private:
    int& depth_;
  };

  // The length of the JSON number `text` opens with (RFC 8259 §6), 0 when it opens with none.
  static size_t NumberLength(std::string_view text) {
    size_t i = 0;
    const auto digits = [&] {
      const size_t from = i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
      return i - from;
    };
    if (i < text.size() && text[i] == '-') ++i;
    if (i < text.size() && text[i] == '0') {
      ++i;
    } else if (digits() == 0) {
      return 0;
    }
    if (i < text.size() && text[i] == '.') {
      ++i;
      if (digits() == 0) return 0;
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
      ++i;
      if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
      if (digits() == 0) return 0;
    }
    return i;
  }

  std::optional<JsonValue> ParseValue() {
    SkipSpace();
    if (pos_ >= text_.size()) return std::nullopt;
    JsonValue v;
    const char c = text_[pos_];
    const Nesting nesting(depth_);
    if ((c == '{' || c == '[') && nesting.too_deep()) return std::nullopt;
    if (c == '{') {
      ++pos_;
      v.type_ = JsonValue::Type::kObject;
      if (Consume('}')) return v;
      do {
        auto key = ParseString();
        if (!key || !Consume(':')) return std::nullopt;
        auto member = ParseValue();
        if (!member) return std::nullopt;
        v.object_[*key] = std::move(*member);
      } while (Consume(','));
      if (!Consume('}')) return std::nullopt;
    } else if (c == '[') {
      ++pos_;
      v.type_ = JsonValue::Type::kArray;
      if (Consume(']')) return v;
      do {
        auto element = ParseValue();
        if (!element) return std::nullopt;
        v.array_.push_back(std::move(*element));
      } while (Consume(','));
      if (!Consume(']')) return std::nullopt;
    } else if (c == '"') {
      auto s = ParseString();
      if (!s) return std::nullopt;
      v.type_ = JsonValue::Type::kString;
      v.string_ = std::move(*s);
    } else if (ConsumeWord("true") || ConsumeWord("false")) {
      v.type_ = JsonValue::Type::kBool;
      v.bool_ = text_[pos_ - 1] == 'e' && text_[pos_ - 2] == 'u';
    } else if (ConsumeWord("null")) {
      v.type_ = JsonValue::Type::kNull;
    } else {
      // JSON's number grammar only: strtod alone also takes nan, inf, hex and a leading '+'.
      const size_t length = NumberLength(text_.substr(pos_));
      if (length == 0) return std::nullopt;
      const std::string number(text_.substr(pos_, length));
      v.number_ = std::strtod(number.c_str(), nullptr);
      if (!std::isfinite(v.number_)) return std::nullopt;  // 1e999: no double holds it
      pos_ += length;
      v.type_ = JsonValue::Type::kNumber;
    }
    return v;
  }

  std::string_view text_;
  size_t pos_ = 0;
  int depth_ = 0;  // arrays and objects open around the value being parsed
};

std::optional<JsonValue> JsonValue::Parse(std::string_view text) {
  return JsonParser(text).ParseDocument();
}

const JsonValue& JsonValue::operator[](const std::string& key) const {
  static const JsonValue kNull;
  auto it = object_.find(key);
  return it == object_.end() ? kNull : it->second;
}

const JsonValue& JsonValue::operator[](size_t index) const {
  static const JsonValue kNull;
  return index < array_.size() ? array_[index] : kNull;
}

}  // namespace placegraph::json
