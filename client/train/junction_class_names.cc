#include "client/train/junction_class_names.h"

#include <cctype>
#include <string>

namespace placegraph::train {

std::string_view JunctionClassName(core::JunctionType type) {
  switch (type) {
    case core::JunctionType::kNone: return "NONE";
    case core::JunctionType::kEnd: return "END";
    case core::JunctionType::kT: return "T";
    case core::JunctionType::kL: return "L";
    case core::JunctionType::kCross: return "CROSS";
  }
  return "?";
}

std::optional<core::JunctionType> ParseJunctionClass(std::string_view name) {
  std::string upper(name);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const core::JunctionType type : kAllJunctionClasses) {
    if (JunctionClassName(type) == upper) return type;
  }
  return std::nullopt;
}

}  // namespace placegraph::train
