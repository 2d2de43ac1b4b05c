#include "client/sim/coco_classes.h"

namespace placegraph::sim {

std::optional<uint16_t> CocoClassId(std::string_view name) {
  for (size_t i = 0; i < kCocoClassNames.size(); ++i) {
    if (kCocoClassNames[i] == name) return static_cast<uint16_t>(i);
  }
  return std::nullopt;
}

}  // namespace placegraph::sim
