// An object's place on a corridor edge (topological-localization-edge-weights Table 1, Fig. 4):
// d_n along the edge from its reference junction, d_e across it, and the visibility flag from the
// directions it was seen travelling. The edge-object store calls it whenever an edge moves.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_PLACEMENT_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_PLACEMENT_H_

#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace placegraph::mapping::edge_objects {

// A corridor edge as a straight segment: its reference junction (from, the edge's lower id) and
// its other end, where they are now.
struct EdgeGeometry {
  uint64_t edge_id = 0;
  uint64_t from_id = 0, to_id = 0;
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
};

struct EdgePlacement {
  double d_n_m = 0;  // signed: negative behind the reference junction
  double d_e_m = 0;  // signed: positive left of reference -> other end
};

// Where `position` lies relative to the edge; none when its ends coincide (no direction).
std::optional<EdgePlacement> PlaceOnEdge(const EdgeGeometry& edge, const Eigen::Vector2d& position);

// Whether a robot at `observer` was travelling along the edge: it lies within `margin_m` of the
// segment (ends included).
bool AlongEdge(const EdgeGeometry& edge, const Eigen::Vector2d& observer, double margin_m);

// +1 when `direction` points from the reference junction to the other end, -1 against it.
int8_t TravelSign(const EdgeGeometry& edge, const Eigen::Vector2d& direction);

// Table 1's flag: 1 seen only travelling away from the reference junction, -1 only towards it, 0 both.
int8_t VisibilityFlag(bool seen_away, bool seen_towards);

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_PLACEMENT_H_
