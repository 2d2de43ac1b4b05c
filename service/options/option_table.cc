#include "service/options/option_table.h"

namespace placegraph::options {

Status Codec<bool>::Parse(std::string_view text, bool& value) {
  if (text == "true" || text == "1") {
    value = true;
  } else if (text == "false" || text == "0") {
    value = false;
  } else {
    return InvalidArgument("expects true or false, got '" + std::string(text) + "'");
  }
  return Status::Ok();
}

namespace internal {

std::string JoinedChoices(const std::vector<std::string>& choices) {
  std::string joined;
  for (const std::string& choice : choices) joined += (joined.empty() ? "" : ", ") + choice;
  return joined;
}

}  // namespace internal

std::string FormatConfig(const std::vector<OptionLine>& lines) {
  std::string text;
  for (const OptionLine& line : lines) {
    text += line.key + " = " + line.value;
    if (!line.comment.empty()) text += "  # " + line.comment;
    text += "\n";
  }
  return text;
}

}  // namespace placegraph::options
