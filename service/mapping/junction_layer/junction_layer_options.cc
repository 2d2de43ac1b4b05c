#include "service/mapping/junction_layer/junction_layer_options.h"

#include <string>
#include <utility>

namespace placegraph::mapping::junction_layer {

Status CorridorEdgeOptions::Validate() const {
  if (!(max_length_m > 0)) return InvalidArgument("max_length_m must be > 0");
  return Status::Ok();
}

Status JunctionLayerOptions::Validate() const {
  const std::pair<const char*, Status> parts[] = {
      {"gate", gate.Validate()},
      {"placement", placement.Validate()},
      {"clustering", clustering.Validate()},
      {"patrol", patrol.Validate()},
      {"edges", edges.Validate()},
  };
  for (const auto& [part, status] : parts) {
    if (!status.ok()) return InvalidArgument(std::string(part) + "." + status.message());
  }
  return Status::Ok();
}

namespace {

const options::OptionTable<CorridorEdgeOptions>& CorridorEdgeOptionTable() {
  using O = CorridorEdgeOptions;
  static const options::OptionTable<O> table = {
      options::Field("max_length_m", &O::max_length_m, "a longer walk between two junctions makes no corridor edge"),
  };
  return table;
}

}  // namespace

const options::OptionTable<JunctionLayerOptions>& JunctionLayerOptionTable() {
  using O = JunctionLayerOptions;
  static const options::OptionTable<O> table = [] {
    options::OptionTable<O> t;
    options::AddPart(t, "gate", &O::gate, StraightMotionGateOptionTable());
    options::AddPart(t, "placement", &O::placement, ObservationPlacementOptionTable());
    options::AddPart(t, "clustering", &O::clustering, JunctionClusteringOptionTable());
    options::AddPart(t, "patrol", &O::patrol, PatrolOptionTable());
    options::AddPart(t, "edges", &O::edges, CorridorEdgeOptionTable());
    return t;
  }();
  return table;
}

}  // namespace placegraph::mapping::junction_layer
