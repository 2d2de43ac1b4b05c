#include "service/options/flags.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <sstream>

namespace placegraph::options {
namespace {

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string joined;
  for (const std::string& choice : choices) {
    if (!joined.empty()) joined += ", ";
    joined += choice;
  }
  return joined;
}

}  // namespace

Flags::Flag& Flags::Declare(std::string name, Flag flag) {
  assert(!name.empty() && name.rfind("-", 0) != 0 && "declare flags without the leading dashes");
  const auto [it, inserted] = flags_.emplace(name, std::move(flag));
  assert(inserted && "flag declared twice");
  (void)inserted;
  order_.push_back(std::move(name));
  return it->second;
}

void Flags::DefineString(std::string name, std::string default_value, std::string value_name,
                         std::string help) {
  Flag flag;
  flag.kind = Kind::kString;
  flag.value_name = std::move(value_name);
  flag.help = std::move(help);
  flag.default_text = default_value;
  flag.string_value = std::move(default_value);
  Declare(std::move(name), std::move(flag));
}

void Flags::DefineInt(std::string name, int64_t default_value, int64_t min, int64_t max,
                      std::string value_name, std::string help) {
  assert(min <= default_value && default_value <= max);
  Flag flag;
  flag.kind = Kind::kInt;
  flag.value_name = std::move(value_name);
  flag.help = std::move(help);
  flag.default_text = std::to_string(default_value);
  flag.int_value = default_value;
  flag.min = min;
  flag.max = max;
  Declare(std::move(name), std::move(flag));
}

void Flags::DefineChoice(std::string name, std::string default_value,
                         std::vector<std::string> choices, std::string help) {
  assert(std::find(choices.begin(), choices.end(), default_value) != choices.end());
  Flag flag;
  flag.kind = Kind::kChoice;
  flag.value_name.clear();
  for (const std::string& choice : choices) {
    flag.value_name += (flag.value_name.empty() ? "" : "|") + choice;
  }
  flag.help = std::move(help);
  flag.default_text = default_value;
  flag.string_value = std::move(default_value);
  flag.choices = std::move(choices);
  Declare(std::move(name), std::move(flag));
}

void Flags::DefineBool(std::string name, std::string help) {
  Flag flag;
  flag.kind = Kind::kBool;
  flag.help = std::move(help);
  Declare(std::move(name), std::move(flag));
}

Status Flags::Assign(const std::string& name, Flag& flag, const std::string& value) {
  switch (flag.kind) {
    case Kind::kString: flag.string_value = value; break;
    case Kind::kChoice:
      if (std::find(flag.choices.begin(), flag.choices.end(), value) == flag.choices.end()) {
        return InvalidArgument("flag --" + name + " must be one of " + JoinChoices(flag.choices) +
                               ", got '" + value + "'");
      }
      flag.string_value = value;
      break;
    case Kind::kInt: {
      int64_t parsed = 0;
      const char* end = value.data() + value.size();
      const auto [ptr, error] = std::from_chars(value.data(), end, parsed);
      if (value.empty() || error == std::errc::invalid_argument || ptr != end) {
        return InvalidArgument("flag --" + name + " expects an integer, got '" + value + "'");
      }
      if (error == std::errc::result_out_of_range || parsed < flag.min || parsed > flag.max) {
        return InvalidArgument("flag --" + name + " must be between " + std::to_string(flag.min) +
                               " and " + std::to_string(flag.max) + ", got " + value);
      }
      flag.int_value = parsed;
      break;
    }
    case Kind::kBool:
      if (value == "true" || value == "1") {
        flag.bool_value = true;
      } else if (value == "false" || value == "0") {
        flag.bool_value = false;
      } else {
        return InvalidArgument("flag --" + name + " expects true or false, got '" + value + "'");
      }
      break;
  }
  flag.set = true;
  return Status::Ok();
}

Status Flags::Parse(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--") {
      positional_.insert(positional_.end(), args.begin() + i + 1, args.end());
      break;
    }
    if (arg == "-h" && flags_.count("help") != 0) {
      flags_.find("help")->second.bool_value = true;
      flags_.find("help")->second.set = true;
      continue;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      positional_.push_back(arg);
      continue;
    }
    if (arg[1] != '-' || arg.size() == 2) {
      return InvalidArgument("unknown flag " + arg + " (flags are spelled --name)");
    }
    const size_t equals = arg.find('=');
    const std::string name = arg.substr(2, equals == std::string::npos ? equals : equals - 2);
    const auto it = flags_.find(name);
    if (it == flags_.end()) return InvalidArgument("unknown flag --" + name);
    Flag& flag = it->second;
    if (equals != std::string::npos) {
      if (Status s = Assign(name, flag, arg.substr(equals + 1)); !s.ok()) return s;
      continue;
    }
    if (flag.kind == Kind::kBool) {
      flag.bool_value = true;
      flag.set = true;
      continue;
    }
    // A following "--other" means the value was forgotten; "-5" is still a value (range-checked).
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
      return InvalidArgument("flag --" + name + " needs a value" +
                             (flag.value_name.empty() ? "" : " (" + flag.value_name + ")"));
    }
    if (Status s = Assign(name, flag, args[++i]); !s.ok()) return s;
  }
  return Status::Ok();
}

const Flags::Flag& Flags::Find(std::string_view name, Kind kind) const {
  const auto it = flags_.find(name);
  assert(it != flags_.end() && "flag not declared");
  assert((it->second.kind == kind || (kind == Kind::kString && it->second.kind == Kind::kChoice)) &&
         "flag read as the wrong type");
  (void)kind;
  return it->second;
}

const std::string& Flags::GetString(std::string_view name) const {
  return Find(name, Kind::kString).string_value;
}

int64_t Flags::GetInt(std::string_view name) const { return Find(name, Kind::kInt).int_value; }

bool Flags::GetBool(std::string_view name) const { return Find(name, Kind::kBool).bool_value; }

bool Flags::WasSet(std::string_view name) const {
  const auto it = flags_.find(name);
  assert(it != flags_.end() && "flag not declared");
  return it->second.set;
}

std::string Flags::Describe() const {
  std::vector<std::string> left;
  size_t width = 0;
  for (const std::string& name : order_) {
    const Flag& flag = flags_.find(name)->second;
    left.push_back("--" + name + (flag.value_name.empty() ? "" : " " + flag.value_name));
    width = std::max(width, left.back().size());
  }
  std::ostringstream out;
  for (size_t i = 0; i < order_.size(); ++i) {
    const Flag& flag = flags_.find(order_[i])->second;
    out << "  " << left[i] << std::string(width - left[i].size() + 2, ' ') << flag.help;
    if (!flag.default_text.empty()) out << " (default " << flag.default_text << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace placegraph::options
