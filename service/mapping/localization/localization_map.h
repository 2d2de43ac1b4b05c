// A map's junction layer indexed for localization: junctions, each corridor edge in both travel
// directions with its heading and its objects as seen travelling that way, and the directed edges
// grouped by end types and sorted by length. The path search and the enumerator read it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_H_

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "service/core/queries.h"
#include "service/mapping/localization/object_correspondence.h"
#include "service/mapping/localization/path_localizer.h"

namespace placegraph::mapping::localization {

struct MapJunction {
  uint64_t id = 0;
  core::JunctionType type = core::JunctionType::kNone;
  double x = 0, y = 0;
};

// One corridor edge travelled one way. Directed edges 2i and 2i + 1 are the two ways of stored
// edge i (Reverse()).
struct DirectedEdge {
  uint64_t edge_id = 0;    // CorridorEdgeInfo::edge_id
  uint32_t from = 0, to = 0;  // junction indices, in travel order
  double length_m = 0;
  // Heading of travel (rad, map frame): corridors are approximately straight, so the chord's from
  // the junction positions, the same at both ends.
  double heading_rad = 0;
  uint32_t objects_begin = 0, objects_end = 0;  // into the map's objects, sorted for correspondence
};

inline uint32_t Reverse(uint32_t directed_edge) { return directed_edge ^ 1u; }

inline constexpr int kJunctionTypeCount = 5;  // kNone .. kCross

class LocalizationMap {
 public:
  LocalizationMap(const std::vector<core::JunctionInfo>& junctions, const std::vector<core::CorridorEdgeInfo>& edges,
                  const std::vector<core::EdgeObject>& objects);

  const std::vector<MapJunction>& junctions() const { return junctions_; }
  const std::vector<DirectedEdge>& edges() const { return edges_; }
  // The objects visible travelling `e`, d_n from its start, sorted by class then d_n.
  std::span<const PlacedObject> objects(uint32_t e) const {
    return {objects_.data() + edges_[e].objects_begin, objects_.data() + edges_[e].objects_end};
  }
  // The directed edges leaving junction index j.
  std::span<const uint32_t> outgoing(uint32_t j) const {
    return {out_edges_.data() + out_begin_[j], out_edges_.data() + out_begin_[j + 1]};
  }
  // The directed edges from a junction of type `from` to one of type `to`, shortest first.
  std::span<const uint32_t> by_types(core::JunctionType from, core::JunctionType to) const {
    return by_types_[static_cast<int>(from) * kJunctionTypeCount + static_cast<int>(to)];
  }
  core::JunctionType type_at(uint32_t j) const { return junctions_[j].type; }

 private:
  std::vector<MapJunction> junctions_;
  std::vector<DirectedEdge> edges_;
  std::vector<PlacedObject> objects_;
  std::vector<uint32_t> out_begin_, out_edges_;
  std::array<std::vector<uint32_t>, kJunctionTypeCount * kJunctionTypeCount> by_types_;
};

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_LOCALIZATION_MAP_H_
