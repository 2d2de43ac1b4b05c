// Where a junction observation is put: the classifier reads a junction while the robot arrives
// at it, up to a few metres before its centre (lidar-signature-node-classification §5: "a little
// before ... entering the zone of influence"), so the observation is placed ahead of the scan
// pose along the heading, never beyond the free space the scan shows straight ahead.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_OBSERVATION_PLACEMENT_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_OBSERVATION_PLACEMENT_H_

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::junction_layer {

struct ObservationPlacementOptions {
  double lookahead_m = 0.6;        // an observation lies this far ahead of the scan pose along its heading ...
  double wall_margin_m = 1.0;      // ... but at least this far short of the nearest return straight ahead
  double ahead_sector_deg = 5.0;   // "straight ahead": beams within this of the heading (no return: open)

  // Names the broken rule: lookahead and margin >= 0, sector in (0, 90].
  Status Validate() const;
  bool operator==(const ObservationPlacementOptions&) const = default;
};
const options::OptionTable<ObservationPlacementOptions>& ObservationPlacementOptionTable();

// The observation's position for `scan` taken at `position` heading `yaw` (the scan's sensor
// frame is the robot's): position + min(lookahead, ahead − margin, ≥ 0) along the heading, where
// `ahead` is the nearest valid return (finite, ≥ 0.05 m, below range_max) within the sector.
Eigen::Vector2d PlaceObservation(const core::Scan& scan, const Eigen::Vector2d& position, double yaw,
                                 const ObservationPlacementOptions& options);

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_OBSERVATION_PLACEMENT_H_
