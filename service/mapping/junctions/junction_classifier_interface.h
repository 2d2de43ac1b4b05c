// What the junction layer asks of a laser classifier: the junction type one scan shows
// (lidar-signature-node-classification §3). The SVM on the scan signature implements it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_INTERFACE_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_INTERFACE_H_

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::mapping::junctions {

class JunctionClassifierInterface {
 public:
  virtual ~JunctionClassifierInterface() = default;

  // NONE, END, T, L or CROSS for `scan`; InvalidArgument when the scan holds too few usable
  // beams in the classified sector to say (the caller skips it, it is no observation).
  virtual Result<core::JunctionType> Classify(const core::Scan& scan) const = 0;
};

}  // namespace placegraph::mapping::junctions

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTIONS_JUNCTION_CLASSIFIER_INTERFACE_H_
