#include "service/snapshot/snapshot_check.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "service/core/junction_graph.h"

namespace placegraph::snapshot {
namespace {

std::string Id(uint64_t id) { return std::to_string(id); }

}  // namespace

Status CheckSnapshot(const MapSnapshot& s) {
  std::set<uint64_t> places;
  for (const core::PlaceInfo& p : s.places) {
    if (p.place_id == 0 || !places.insert(p.place_id).second) {
      return InvalidArgument("place id " + Id(p.place_id) + " is 0 or listed twice");
    }
  }
  for (const core::PlaceInfo& p : s.places) {
    if (p.merged_into_id != 0 && !places.contains(p.merged_into_id)) {
      return InvalidArgument("place " + Id(p.place_id) + " is merged into place " + Id(p.merged_into_id) +
                             ", which the snapshot lacks");
    }
  }
  std::set<uint64_t> ids;
  for (const core::PlaceEdge& e : s.place_edges) {
    if (e.id == 0 || e.id >= core::kCorridorEdgeIdBase || !ids.insert(e.id).second) {
      return InvalidArgument("place edge id " + Id(e.id) + " is 0, 2^48 or more, or listed twice");
    }
    if (!places.contains(e.from) || !places.contains(e.to)) {
      return InvalidArgument("place edge " + Id(e.id) + " joins " + Id(e.from) + " and " + Id(e.to) +
                             ", not two places of the snapshot");
    }
  }
  std::set<std::pair<std::string, uint64_t>> keyframes;
  for (const core::KeyframeInfo& k : s.keyframes) {
    if (k.robot_id.empty() || !keyframes.emplace(k.robot_id, k.keyframe_id).second) {
      return InvalidArgument("keyframe '" + k.robot_id + "'/" + Id(k.keyframe_id) + " has no robot or is listed twice");
    }
    if (k.place_id == 0) continue;
    if (!places.contains(k.place_id)) {
      return InvalidArgument("keyframe '" + k.robot_id + "'/" + Id(k.keyframe_id) + " names place " + Id(k.place_id) +
                             ", which the snapshot lacks");
    }
  }
  std::set<uint64_t> junctions;
  for (const core::JunctionInfo& j : s.junctions) {
    if (j.junction_id == 0 || j.junction_id >= core::kCorridorEdgeIdBase || !junctions.insert(j.junction_id).second) {
      return InvalidArgument("junction id " + Id(j.junction_id) + " is 0, 2^48 or more, or listed twice");
    }
    if (j.place_id != 0 && !places.contains(j.place_id)) {
      return InvalidArgument("junction " + Id(j.junction_id) + " lies in place " + Id(j.place_id) +
                             ", which the snapshot lacks");
    }
  }
  ids.clear();
  for (const core::CorridorEdgeInfo& e : s.corridor_edges) {
    if (e.edge_id <= core::kCorridorEdgeIdBase || e.edge_id >= core::kMembershipEdgeIdBase || !ids.insert(e.edge_id).second) {
      return InvalidArgument("corridor edge id " + Id(e.edge_id) + " is not 2^48 + a layer id below 2^48, or listed twice");
    }
    if (!junctions.contains(e.from_id) || !junctions.contains(e.to_id)) {
      return InvalidArgument("corridor edge " + Id(e.edge_id) + " joins " + Id(e.from_id) + " and " + Id(e.to_id) +
                             ", not two junctions of the snapshot");
    }
  }
  std::set<uint64_t> objects;
  for (const EdgeObject& o : s.edge_objects) {
    if (o.object_id == 0 || !objects.insert(o.object_id).second) {
      return InvalidArgument("edge object id " + Id(o.object_id) + " is 0 or listed twice");
    }
    if (!ids.contains(o.edge_id)) {
      return InvalidArgument("edge object " + Id(o.object_id) + " stands on edge " + Id(o.edge_id) +
                             ", not a corridor edge of the snapshot");
    }
    if (!std::isfinite(o.d_n) || !std::isfinite(o.d_e)) {
      return InvalidArgument("edge object " + Id(o.object_id) + " has a d_n or d_e that is not finite");
    }
  }
  // One state per edge (and per robot and edge): a second one would make the map depend on
  // which the importer read last (found by placegraph-fuzz-snapshot).
  std::set<uint64_t> blocked;
  for (const EdgeBlock& b : s.blocked) {
    if (!blocked.insert(b.edge_id).second) {
      return InvalidArgument("edge " + Id(b.edge_id) + " is blocked twice");
    }
  }
  std::set<std::pair<std::string, uint64_t>> restricted;
  for (const EdgeRestriction& r : s.restrictions) {
    if (!restricted.emplace(r.robot_id, r.edge_id).second) {
      return InvalidArgument("edge " + Id(r.edge_id) + " is restricted twice for robot '" + r.robot_id + "'");
    }
  }
  std::set<uint64_t> timed;
  for (const TraversalStatistics& t : s.traversal_statistics) {
    if (!timed.insert(t.edge_id).second) {
      return InvalidArgument("edge " + Id(t.edge_id) + " has its traversal statistics twice");
    }
  }
  return Status::Ok();
}

}  // namespace placegraph::snapshot
