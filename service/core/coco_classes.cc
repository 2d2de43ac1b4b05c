#include "service/core/coco_classes.h"

#include "service/core/place_graph.h"

namespace placegraph::core {

static_assert(kNumCocoClasses == kObjectClassCount, "place histograms are over the COCO-80 classes");

std::optional<uint16_t> CocoClassId(std::string_view name) {
  for (size_t i = 0; i < kCocoClassNames.size(); ++i) {
    if (kCocoClassNames[i] == name) return static_cast<uint16_t>(i);
  }
  return std::nullopt;
}

}  // namespace placegraph::core
