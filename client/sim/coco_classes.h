// The simulator's detector speaks the map model's COCO-80 vocabulary (service/core/coco_classes.h).
#ifndef PLACEGRAPH_CLIENT_SIM_COCO_CLASSES_H_
#define PLACEGRAPH_CLIENT_SIM_COCO_CLASSES_H_

#include "service/core/coco_classes.h"

namespace placegraph::sim {

using core::CocoClassId;
using core::kCocoClassNames;
using core::kNumCocoClasses;

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_COCO_CLASSES_H_
