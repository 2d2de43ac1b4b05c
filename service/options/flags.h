// Flags: the command-line flags of one program, declared with defaults, then parsed. The CLI's
// command runner, placegraphd's option table, the simulator, placegraph-eval and the benchmarks use it.
#ifndef PLACEGRAPH_SERVICE_OPTIONS_FLAGS_H_
#define PLACEGRAPH_SERVICE_OPTIONS_FLAGS_H_

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "service/core/status.h"

namespace placegraph::options {

class Flags {
 public:
  // Declares a flag. `value_name` is how the usage text shows its value ("N", "MS", "M").
  // Declaring the same name twice is a programmer error.
  void DefineString(std::string name, std::string default_value, std::string value_name,
                    std::string help);
  // Integers are range-checked at parse time so commands never see an out-of-range value.
  void DefineInt(std::string name, int64_t default_value, int64_t min, int64_t max,
                 std::string value_name, std::string help);
  // A string limited to `choices`; the default must be one of them.
  void DefineChoice(std::string name, std::string default_value, std::vector<std::string> choices,
                    std::string help);
  // Off unless given: "--name", "--name=true" or "--name=false".
  void DefineBool(std::string name, std::string help);

  // Parses the arguments that follow the command words. Accepts "--name value", "--name=value",
  // bare boolean "--name", "-h" for "--help" when a help flag is declared, and "--" to end flags;
  // every other argument is positional. Errors (kInvalidArgument, message names the flag): unknown
  // flag, missing value, value that is not an integer, out of range, or not one of the choices.
  Status Parse(const std::vector<std::string>& args);

  // Values after Parse (the defaults before). Asking for an undeclared flag is a programmer error.
  const std::string& GetString(std::string_view name) const;
  int64_t GetInt(std::string_view name) const;
  bool GetBool(std::string_view name) const;
  // True when the flag appeared on the command line (even with its default value).
  bool WasSet(std::string_view name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  // One line per flag, in declaration order: "  --domain N      DDS domain id (default 0)".
  std::string Describe() const;

 private:
  enum class Kind { kString, kInt, kChoice, kBool };
  struct Flag {
    Kind kind = Kind::kString;
    std::string value_name;
    std::string help;
    std::string default_text;  // shown in Describe(); empty for booleans
    std::string string_value;
    int64_t int_value = 0;
    int64_t min = 0;
    int64_t max = 0;
    std::vector<std::string> choices;
    bool bool_value = false;
    bool set = false;
  };

  Flag& Declare(std::string name, Flag flag);
  const Flag& Find(std::string_view name, Kind kind) const;
  Status Assign(const std::string& name, Flag& flag, const std::string& value);

  std::map<std::string, Flag, std::less<>> flags_;
  std::vector<std::string> order_;  // declaration order, for Describe()
  std::vector<std::string> positional_;
};

}  // namespace placegraph::options

#endif  // PLACEGRAPH_SERVICE_OPTIONS_FLAGS_H_
