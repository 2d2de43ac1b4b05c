// An options struct's table: for each member its key, how its value reads and prints as text, and
// a one-line comment. Written once next to the struct; placegraphd parses its config file and
// flags with the tables and prints --print-config from them, so keys and comments live in one place.
#ifndef PLACEGRAPH_SERVICE_OPTIONS_OPTION_TABLE_H_
#define PLACEGRAPH_SERVICE_OPTIONS_OPTION_TABLE_H_

#include <array>
#include <chrono>
#include <charconv>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/options/flags.h"

namespace placegraph::options {

// How a value is written: what the flag parser and the usage text need to know.
enum class ValueKind { kBool, kInteger, kReal, kText, kChoice };

// One member of an options struct T. Keys of a struct's own table are its members' names
// ("th", "enabled"); a table that holds another struct's table prefixes them with the member
// that holds it ("change.th"), so a key is the member's path. `member` is that path as T's
// Validate() spells it at the start of its message; it differs from `key` only where a key is
// older than the table (placegraphd's "max-batch-delay-ms" is member "store.max_batch_delay").
template <typename T>
struct Option {
  std::string key;
  std::string member;
  std::string comment;  // one line, no '#'
  ValueKind kind = ValueKind::kText;
  std::string value_name;            // shown after the flag in a usage text: "N", "MS", "a|b"
  std::vector<std::string> choices;  // kChoice: every accepted word
  std::function<std::string(const T&)> print;
  // Reads `text` into the member: type and choice errors only (ranges are T::Validate()'s), the
  // message without the key ("expects an integer, got 'x'").
  std::function<Status(T&, std::string_view text)> parse;
};

template <typename T>
using OptionTable = std::vector<Option<T>>;

// A key, its value as text and its comment: one line of a config file, and what the `config`
// service sends (the same type, so the daemon serves its lines as they are).
using OptionLine = core::ConfigEntry;

// How one C++ type reads and prints. Specialised for bool, integers, reals, strings and
// milliseconds; printing then parsing gives back the same value.
template <typename M, typename Enable = void>
struct Codec;

template <>
struct Codec<bool> {
  static constexpr ValueKind kKind = ValueKind::kBool;
  static std::string Print(bool value) { return value ? "true" : "false"; }
  static Status Parse(std::string_view text, bool& value);
};

template <typename M>
struct Codec<M, std::enable_if_t<std::is_integral_v<M> && !std::is_same_v<M, bool>>> {
  static constexpr ValueKind kKind = ValueKind::kInteger;
  static std::string Print(M value) { return std::to_string(value); }
  static Status Parse(std::string_view text, M& value) {
    M parsed{};
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, parsed);
    const char* what = std::is_signed_v<M> ? "an integer" : "a non-negative integer";
    if (text.empty() || error == std::errc::invalid_argument || ptr != end) {
      return InvalidArgument(std::string("expects ") + what + ", got '" + std::string(text) + "'");
    }
    if (error == std::errc::result_out_of_range) {
      return InvalidArgument(std::string("expects ") + what + " of at most " +
                             std::to_string(std::numeric_limits<M>::max()) + ", got " +
                             std::string(text));
    }
    value = parsed;
    return Status::Ok();
  }
};

template <typename M>
struct Codec<M, std::enable_if_t<std::is_floating_point_v<M>>> {
  static constexpr ValueKind kKind = ValueKind::kReal;
  // The shortest text that reads back as the same value.
  static std::string Print(M value) {
    char buffer[64];
    const auto [ptr, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    (void)error;
    return std::string(buffer, ptr);
  }
  static Status Parse(std::string_view text, M& value) {
    M parsed{};
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, parsed);
    if (text.empty() || error != std::errc() || ptr != end) {
      return InvalidArgument("expects a number, got '" + std::string(text) + "'");
    }
    value = parsed;
    return Status::Ok();
  }
};

template <>
struct Codec<std::string> {
  static constexpr ValueKind kKind = ValueKind::kText;
  static std::string Print(const std::string& value) { return value; }
  static Status Parse(std::string_view text, std::string& value) {
    value = std::string(text);
    return Status::Ok();
  }
};

template <>
struct Codec<std::chrono::milliseconds> {
  static constexpr ValueKind kKind = ValueKind::kInteger;
  static std::string Print(std::chrono::milliseconds value) { return std::to_string(value.count()); }
  static Status Parse(std::string_view text, std::chrono::milliseconds& value) {
    int64_t count = 0;
    if (Status s = Codec<int64_t>::Parse(text, count); !s.ok()) return s;
    value = std::chrono::milliseconds(count);
    return Status::Ok();
  }
};

// An option reached through `ref` (a function T& -> M&), under its own key and member path.
template <typename T, typename Ref>
Option<T> Value(std::string key, std::string member, Ref ref, std::string comment,
                std::string value_name = "") {
  using M = std::remove_reference_t<std::invoke_result_t<Ref, T&>>;
  Option<T> option;
  option.key = std::move(key);
  option.member = std::move(member);
  option.comment = std::move(comment);
  option.kind = Codec<M>::kKind;
  option.value_name = std::move(value_name);
  // `ref` only reads here; it is one function for both directions.
  option.print = [ref](const T& options) { return Codec<M>::Print(ref(const_cast<T&>(options))); };
  option.parse = [ref](T& options, std::string_view text) { return Codec<M>::Parse(text, ref(options)); };
  return option;
}

// The member `pointer` of T, keyed by its name (`key` must spell the member's name).
template <typename T, typename M>
Option<T> Field(std::string key, M T::*pointer, std::string comment) {
  std::string member = key;
  return Value<T>(std::move(key), std::move(member), [pointer](T& options) -> M& { return options.*pointer; },
                  std::move(comment));
}

namespace internal {
template <typename E>
bool Parsed(const std::optional<E>& parsed) { return parsed.has_value(); }
template <typename E>
bool Parsed(const Result<E>& parsed) { return parsed.ok(); }
std::string JoinedChoices(const std::vector<std::string>& choices);
}  // namespace internal

// An enum reached through `ref`, written as one of `choices`; `parse` (the enum's own parser,
// returning std::optional<E> or Result<E>) reads a word, and a value prints as the first choice
// that parses to it, so the enum's names are written once, in its parser.
template <typename T, typename Ref, typename Parse>
Option<T> Choice(std::string key, std::string member, Ref ref, std::vector<std::string> choices, Parse parse,
                 std::string comment) {
  Option<T> option;
  option.key = std::move(key);
  option.member = std::move(member);
  option.comment = std::move(comment);
  option.kind = ValueKind::kChoice;
  option.choices = choices;
  for (const std::string& choice : choices) option.value_name += (option.value_name.empty() ? "" : "|") + choice;
  option.print = [ref, choices, parse](const T& options) {
    const auto value = ref(const_cast<T&>(options));
    for (const std::string& choice : choices) {
      const auto parsed = parse(choice);
      if (internal::Parsed(parsed) && *parsed == value) return choice;
    }
    return std::string("?");  // a value without a name: the choices list is incomplete
  };
  option.parse = [ref, choices, parse](T& options, std::string_view text) -> Status {
    for (const std::string& choice : choices) {
      if (choice != text) continue;
      const auto parsed = parse(choice);
      if (!internal::Parsed(parsed)) break;
      ref(options) = *parsed;
      return Status::Ok();
    }
    return InvalidArgument("must be one of " + internal::JoinedChoices(choices) + ", got '" + std::string(text) +
                           "'");
  };
  return option;
}

// The member `pointer` of T, an enum, keyed by its name.
template <typename T, typename E, typename Parse>
Option<T> ChoiceField(std::string key, E T::*pointer, std::vector<std::string> choices, Parse parse,
                      std::string comment) {
  std::string member = key;
  return Choice<T>(std::move(key), std::move(member), [pointer](T& options) -> E& { return options.*pointer; },
                   std::move(choices), std::move(parse), std::move(comment));
}

// Appends `part_table` (the table of T's member `part`) to `table`, its keys and member paths
// prefixed with `prefix` and a dot.
template <typename T, typename Part>
void AddPart(OptionTable<T>& table, const std::string& prefix, Part T::*part, const OptionTable<Part>& part_table) {
  for (const Option<Part>& inner : part_table) {
    Option<T> option;
    option.key = prefix + "." + inner.key;
    option.member = prefix + "." + inner.member;
    option.comment = inner.comment;
    option.kind = inner.kind;
    option.value_name = inner.value_name;
    option.choices = inner.choices;
    option.print = [part, print = inner.print](const T& options) { return print(options.*part); };
    option.parse = [part, parse = inner.parse](T& options, std::string_view text) {
      return parse(options.*part, text);
    };
    table.push_back(std::move(option));
  }
}

// The option of `table` named `key`, or null.
template <typename T>
const Option<T>* FindOption(const OptionTable<T>& table, std::string_view key) {
  for (const Option<T>& option : table) {
    if (option.key == key) return &option;
  }
  return nullptr;
}

// Every option of `table` with its value in `options`, in table order.
template <typename T>
std::vector<OptionLine> DescribeOptions(const OptionTable<T>& table, const T& options) {
  std::vector<OptionLine> lines;
  lines.reserve(table.size());
  for (const Option<T>& option : table) lines.push_back({option.key, option.print(options), option.comment});
  return lines;
}

// Sets the option `key` of `options` from `text`. `where` ("placegraphd.conf:12", "flag") opens
// the message. Errors: kInvalidArgument "WHERE: unknown key 'KEY'" or "WHERE: KEY expects ...".
template <typename T>
Status SetOption(const OptionTable<T>& table, T& options, std::string_view key, std::string_view text,
                 std::string_view where) {
  const Option<T>* option = FindOption(table, key);
  if (option == nullptr) return InvalidArgument(std::string(where) + ": unknown key '" + std::string(key) + "'");
  if (Status s = option->parse(options, text); !s.ok()) {
    return InvalidArgument(std::string(where) + ": " + std::string(key) + " " + s.message());
  }
  return Status::Ok();
}

// Rewrites a failed Validate() of T (its message opening with the broken member's path) to open
// with that member's key instead, when the two differ: "store.max_batch_delay must be ..." becomes
// "max-batch-delay-ms must be ...". Other messages are returned as they are.
template <typename T>
Status NamingKeys(const OptionTable<T>& table, const Status& status) {
  if (status.ok()) return status;
  const std::string& message = status.message();
  for (const Option<T>& option : table) {
    const std::string& member = option.member;
    if (message.size() > member.size() && message.compare(0, member.size(), member) == 0 &&
        message[member.size()] == ' ') {
      return Status(status.code(), option.key + message.substr(member.size()));
    }
  }
  return status;
}

// An enum's names, written once: its parser and its list of choices both read them.
template <typename E, size_t N>
using EnumNames = std::array<std::pair<E, std::string_view>, N>;

template <typename E, size_t N>
std::optional<E> ParseEnum(const EnumNames<E, N>& names, std::string_view text) {
  for (const auto& [value, name] : names) {
    if (name == text) return value;
  }
  return std::nullopt;
}

template <typename E, size_t N>
std::string_view EnumName(const EnumNames<E, N>& names, E value) {
  for (const auto& [candidate, name] : names) {
    if (candidate == value) return name;
  }
  return "?";
}

template <typename E, size_t N>
std::vector<std::string> EnumChoices(const EnumNames<E, N>& names) {
  std::vector<std::string> choices;
  for (const auto& entry : names) choices.emplace_back(entry.second);
  return choices;
}

// Declares one flag per option, named by its key, its default printed from `defaults` (a
// default-constructed T: the struct's own defaults, written nowhere else). Values are taken as
// text and typed by ApplyFlags; only choices are checked by the flag parser.
template <typename T>
void DefineFlags(const OptionTable<T>& table, const T& defaults, Flags& flags) {
  for (const Option<T>& option : table) {
    switch (option.kind) {
      case ValueKind::kBool: flags.DefineBool(option.key, option.comment); break;
      case ValueKind::kChoice:
        flags.DefineChoice(option.key, option.print(defaults), option.choices, option.comment);
        break;
      case ValueKind::kInteger:
      case ValueKind::kReal:
      case ValueKind::kText: {
        const char* fallback = option.kind == ValueKind::kInteger ? "N" : option.kind == ValueKind::kReal ? "X" : "TEXT";
        flags.DefineString(option.key, option.print(defaults), option.value_name.empty() ? fallback : option.value_name,
                           option.comment);
        break;
      }
    }
  }
}

// Sets every option whose flag `flags` saw, in table order. Errors: kInvalidArgument
// "flag --KEY expects ...".
template <typename T>
Status ApplyFlags(const OptionTable<T>& table, const Flags& flags, T& options) {
  for (const Option<T>& option : table) {
    if (!flags.WasSet(option.key)) continue;
    const std::string text =
        option.kind == ValueKind::kBool ? Codec<bool>::Print(flags.GetBool(option.key)) : flags.GetString(option.key);
    if (Status s = option.parse(options, text); !s.ok()) {
      return InvalidArgument("flag --" + option.key + " " + s.message());
    }
  }
  return Status::Ok();
}

// `lines` as config-file text: "key = value  # comment" each.
std::string FormatConfig(const std::vector<OptionLine>& lines);

}  // namespace placegraph::options

#endif  // PLACEGRAPH_SERVICE_OPTIONS_OPTION_TABLE_H_
