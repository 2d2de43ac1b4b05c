// The junction layer of a map: typed junctions (END, T, L, CROSS) clustered from laser-scan
// observations and the corridor edges robots walked between them. The junction layer builds it;
// the daemon stores and serves it.
#ifndef PLACEGRAPH_SERVICE_CORE_JUNCTION_GRAPH_H_
#define PLACEGRAPH_SERVICE_CORE_JUNCTION_GRAPH_H_

#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "service/core/place_graph.h"
#include "service/core/queries.h"

namespace placegraph::core {

// Edge ids of the junction layer share the map's edge table with the place layer's edges, whose
// ids count from 1: a corridor edge is stored as kCorridorEdgeIdBase + its layer id and a
// junction's membership edge (junction -> place) as kMembershipEdgeIdBase + the junction id, so
// the two layers never meet and a client tells them apart by the id.
inline constexpr uint64_t kCorridorEdgeIdBase = uint64_t{1} << 48;
inline constexpr uint64_t kMembershipEdgeIdBase = uint64_t{1} << 49;
// A prior junction (placegraph import-grid) is listed as kPriorIdBase + 1 + its index, and a prior
// corridor edge likewise, so neither meets the online layer's ids (which count from 1).
inline constexpr uint64_t kPriorIdBase = uint64_t{1} << 40;

// "observed", "prior", "confirmed", "contradicted": the CLI's and JSON's spelling.
inline std::string_view JunctionOriginName(JunctionOrigin origin) {
  switch (origin) {
    case JunctionOrigin::kObserved: return "observed";
    case JunctionOrigin::kPrior: return "prior";
    case JunctionOrigin::kConfirmed: return "confirmed";
    case JunctionOrigin::kContradicted: return "contradicted";
  }
  return "observed";
}

// "NONE", "END", "T", "L", "CROSS": the CLI's, JSON's and the junctions table's spelling.
inline std::string_view JunctionTypeName(JunctionType type) {
  switch (type) {
    case JunctionType::kNone: return "NONE";
    case JunctionType::kEnd: return "END";
    case JunctionType::kT: return "T";
    case JunctionType::kL: return "L";
    case JunctionType::kCross: return "CROSS";
  }
  return "NONE";
}
inline std::optional<JunctionType> JunctionTypeFromName(std::string_view name) {
  for (JunctionType t : {JunctionType::kNone, JunctionType::kEnd, JunctionType::kT, JunctionType::kL,
                         JunctionType::kCross}) {
    if (JunctionTypeName(t) == name) return t;
  }
  return std::nullopt;
}

struct Junction {
  uint64_t id = 0;                      // stable for clients; never reused
  JunctionType type = JunctionType::kNone;  // the vote of its recent observations
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // centroid of its type's observations
  uint32_t observations = 0;            // all it ever had
  KeyframeRef keyframe;                 // keyframe of the observation nearest it: its place's
};

// A corridor segment between two junctions (stored with from < to).
struct CorridorEdge {
  uint64_t id = 0;                // the layer's id (stored as kCorridorEdgeIdBase + id)
  uint64_t from = 0;
  uint64_t to = 0;
  double length_m = 0.0;          // travelled, mean over traversals
  double heading_change_rad = 0;  // heading at `to` minus heading at `from`, mean, left positive
  uint32_t traversals = 0;
};

// What one scan changed in the junction layer, for persistence and map events.
struct JunctionChange {
  enum class Kind : uint8_t {
    kJunctionCreated, kJunctionUpdated, kJunctionRemoved, kJunctionMerged,
    kEdgeCreated, kEdgeUpdated, kEdgeRemoved,
  };
  Kind kind = Kind::kJunctionUpdated;
  uint64_t id = 0;           // junction or edge id (the layer's)
  uint64_t merged_into = 0;  // kJunctionMerged: the junction that absorbed it
  bool operator==(const JunctionChange&) const = default;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_JUNCTION_GRAPH_H_
