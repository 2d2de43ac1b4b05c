// Runs one map's junction layer for the mapping worker: feeds it the map's scans (and its edge
// objects the keyframes and detections) and turns what changed into the store's
// JunctionLayerUpdate (each junction with the place it lies in, each object on its edge) and the
// map events to publish once that is committed. The worker owns one per map; worker thread only.
#ifndef PLACEGRAPH_SERVICE_INGEST_JUNCTION_MAPPER_H_
#define PLACEGRAPH_SERVICE_INGEST_JUNCTION_MAPPER_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/junction_graph.h"
#include "service/core/service_messages.h"
#include "service/mapping/edge_objects/edge_object_layer.h"
#include "service/mapping/junction_layer/junction_layer.h"
#include "storage/map_store_interface.h"

namespace placegraph::ingest {

class JunctionMapper {
 public:
  // The public id of the place a keyframe lies in (0: none yet).
  using PlaceOf = std::function<uint64_t(const core::KeyframeRef&)>;
  // What to store of a step and what to announce once it is committed.
  struct Step {
    storage::JunctionLayerUpdate update;
    std::vector<core::MapEvent> events;
  };

  // `association` (null: the rule `edge_objects` names) outlives the mapper.
  JunctionMapper(std::string map_id, std::unique_ptr<mapping::junction_layer::JunctionLayer> layer,
                 const mapping::edge_objects::EdgeObjectOptions& edge_objects = {},
                 const mapping::edge_objects::TrackAssociationInterface* association = nullptr);

  // Where a candidate may become a junction (the worker: a keyframe of a corridor place).
  void SetAdmission(mapping::junction_layer::JunctionClusters::Admission admit) {
    layer_->SetAdmission(std::move(admit));
  }

  // Hands the scan to the layer (in the order the worker takes inputs); its changes wait for TakeStep.
  void AddScan(const core::Scan& scan);
  // Keyframes and their detections, in the same order, make the edge objects.
  void AddKeyframe(const core::Keyframe& keyframe) { objects_.AddKeyframe(keyframe); }
  void AddDetections(const core::DetectionSet& detections) { objects_.AddDetections(detections); }
  // The mapping log's flush point: every track ends and every pass along an edge is complete.
  void Flush() { objects_.Flush(); }

  // What changed since the last step: the junctions and corridor edges the scans touched (with
  // their traversal times), and every junction whose place (the place of the keyframe nearest it,
  // `place_of`) is not the one stored.
  Step TakeStep(const PlaceOf& place_of);

  // The whole layer as it stands, replacing the stored one (a restart's rebuild), and the events of
  // how it differs from `stored`, each with detail "(rebuild)".
  Step Rebuilt(const PlaceOf& place_of, const storage::StoredJunctionLayer& stored);

  const mapping::junction_layer::JunctionLayer& layer() const { return *layer_; }
  const mapping::edge_objects::EdgeObjectLayer& edge_objects() const { return objects_; }

 private:
  core::JunctionInfo Info(const core::Junction& junction, uint64_t place) const;
  static core::CorridorEdgeInfo Info(const core::CorridorEdge& edge);
  // Edge `layer_edge_id`'s timed traversals, whole, into the step's update (by stored id).
  void TakeTimes(uint64_t layer_edge_id, Step& step) const;
  // A stored corridor edge id's segment between its junctions as they are now.
  std::optional<mapping::edge_objects::EdgeGeometry> GeometryOf(uint64_t stored_edge_id) const;
  // The edge objects that changed into `step`, and their edges' events (`announced`: edges the step
  // already announces, whose detail then names the object changes).
  void TakeObjectChanges(Step& step);

  const std::string map_id_;
  std::unique_ptr<mapping::junction_layer::JunctionLayer> layer_;
  std::vector<core::JunctionChange> pending_;
  std::map<uint64_t, uint64_t> stored_places_;  // junction id -> the place stored with it
  mapping::edge_objects::EdgeObjectLayer objects_;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_JUNCTION_MAPPER_H_
