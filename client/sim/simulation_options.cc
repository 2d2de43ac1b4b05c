#include "client/sim/simulation_options.h"

namespace placegraph::sim {

Status SimulationOptions::Validate() const {
  for (const Status& s : {fleet.Validate(), semantics.Validate(), slam.Validate(), detections.Validate(),
                          scans.Validate(), loop_closures.Validate(), junction_truth.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace placegraph::sim
