// The objects of every corridor edge of one map, refined by each pass along their edge and faded
// when passes stop seeing them (topological-localization-edge-weights §3 sub-nodes). Kept in the
// map frame, so an edge whose junctions move or swap ends re-expresses them (d_n, d_e, flag).
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_STORE_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_STORE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "service/core/queries.h"
#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/edge_object_placement.h"

namespace placegraph::mapping::edge_objects {

// One object a pass triangulated.
struct PassObject {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map frame
};

// The edge as it is now; none once it is gone.
using EdgeGeometryOf = std::function<std::optional<EdgeGeometry>(uint64_t edge_id)>;

class EdgeObjectStore {
 public:
  explicit EdgeObjectStore(const EdgeObjectOptions& options);  // options must be valid

  // One robot's pass along `edge` (travel_sign +1 away from its reference junction, -1 towards)
  // saw `objects`: each within merge_radius_m of a stored object of its class on the edge refines
  // it (running mean weighted by observations), the others become objects; a stored object the
  // pass could have seen (its flag allows the direction) and did not misses a pass, and fades
  // after max_missed_passes.
  void AddPass(const EdgeGeometry& edge, int8_t travel_sign, const std::vector<PassObject>& objects);
  // The edge is gone: its objects too.
  void RemoveEdge(uint64_t edge_id);

  // Every object as the map stores it, on its edge as `geometry_of` has it now, by object id.
  // Objects whose edge is gone are left out.
  std::vector<core::EdgeObject> Objects(const EdgeGeometryOf& geometry_of) const;

  // What changed since the last call: objects that differ from what it returned then, and the
  // objects gone (faded, or their edge removed) as it returned them last.
  struct Changes {
    std::vector<core::EdgeObject> upserted;
    std::vector<core::EdgeObject> removed;
  };
  Changes TakeChanges(const EdgeGeometryOf& geometry_of);
  // Forgets what TakeChanges returned: the next call returns every object (a layer replaced whole).
  void ForgetAnnounced() { announced_.clear(); }

  size_t size() const { return objects_.size(); }

 private:
  struct Object {
    uint64_t edge_id = 0;
    uint16_t class_id = 0;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    uint64_t reference = 0;  // the reference junction the two flags below are relative to
    bool seen_away = false, seen_towards = false;
    uint32_t observations = 0, missed_passes = 0;
  };
  std::optional<core::EdgeObject> AsEdgeObject(uint64_t id, const Object& object,
                                               const EdgeGeometryOf& geometry_of) const;

  EdgeObjectOptions options_;
  std::map<uint64_t, Object> objects_;             // by object id
  std::map<uint64_t, core::EdgeObject> announced_;  // what TakeChanges last returned, by id
  uint64_t next_id_ = 1;
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_STORE_H_
