// Every parameter of the online junction layer, one struct per part, named after the laser
// paper's symbols where it has one. The daemon's config (junctions.layer.*) fills it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_OPTIONS_H_

#include "service/core/status.h"
#include "service/mapping/junction_layer/junction_clusters.h"
#include "service/mapping/junction_layer/observation_placement.h"
#include "service/mapping/junction_layer/patrol_passes.h"
#include "service/mapping/junction_layer/straight_motion_gate.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::junction_layer {

struct CorridorEdgeOptions {
  // A longer walk from one junction to the next is no corridor segment (the robot went through
  // rooms, or lost track): it makes no edge.
  double max_length_m = 60.0;

  // Names the broken rule: max_length_m > 0.
  Status Validate() const;
  bool operator==(const CorridorEdgeOptions&) const = default;
};

struct JunctionLayerOptions {
  StraightMotionGateOptions gate;         // when a scan is classified at all (§3.1)
  ObservationPlacementOptions placement;  // where an observation of a junction is put
  JunctionClusteringOptions clustering;   // observations into junctions (§4)
  PatrolOptions patrol;                   // junctions no longer seen (§1)
  CorridorEdgeOptions edges;              // junction-to-junction corridor segments

  // The first broken rule, prefixed with its part ("clustering.d_max_m must be > 0").
  Status Validate() const;
  bool operator==(const JunctionLayerOptions&) const = default;
};

// Every member by its path ("clustering.d_max_m"), with a comment.
const options::OptionTable<JunctionLayerOptions>& JunctionLayerOptionTable();

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_JUNCTION_LAYER_OPTIONS_H_
