// The route graph of one map: places and junctions as nodes, place edges, corridor edges and each
// junction's link to the place it lies in as edges, in contiguous arrays. The daemon's route
// handler keeps one per map and updates it from the map's changes; RouteSearch reads it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GRAPH_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GRAPH_H_

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "service/core/place_graph.h"
#include "service/core/queries.h"

namespace placegraph::mapping::routing {

// A node as clients name it: kind and the layer's id.
struct NodeRef {
  core::NodeKind kind = core::NodeKind::kPlace;
  uint64_t id = 0;
  bool operator==(const NodeRef&) const = default;
};

inline constexpr uint32_t kNoIndex = 0xFFFFFFFFu;

// One node of the dense arrays. A removed node stays (dead) so indices never move.
struct RouteNode {
  NodeRef ref;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // place centroid or junction position
  Eigen::AlignedBox2d extent;                          // places: of their keyframes; junctions: empty
  uint32_t category = 0;                               // places: index into categories(); 0 unknown
  std::array<uint64_t, 2> classes{};                   // places: bit c set when object class c was seen
  core::JunctionType junction_type = core::JunctionType::kNone;
  bool live = false;
  bool HasClass(uint16_t c) const { return c < 128 && (classes[c / 64] >> (c % 64) & 1u); }
};

// One undirected edge. `id` is the stored edge id (core/junction_graph.h: corridor edges from
// kCorridorEdgeIdBase, a junction's place link kMembershipEdgeIdBase + junction id).
struct RouteEdge {
  uint64_t id = 0;
  uint32_t a = kNoIndex, b = kNoIndex;  // node indices
  double length_m = 0;
  bool blocked = false;
  bool live = false;
};

// An arc of the packed adjacency: a node's arcs are one run of `arcs_`.
struct Arc {
  uint32_t target = 0;
  uint32_t edge = 0;  // index into edges()
  double length_m = 0;
};

// What an edge change says, in the layers' own terms.
struct EdgeUpdate {
  uint64_t id = 0;
  NodeRef from, to;
  double length_m = 0;
  bool blocked = false;
};

class RouteGraph {
 public:
  // Upserts a live place (a place merged into another: call RemoveNode). Its edges stay.
  void UpsertPlace(uint64_t id, const Eigen::Vector2d& centroid, const Eigen::AlignedBox2d& extent,
                   const std::string& category, const std::array<uint32_t, core::kObjectClassCount>& counts);
  // Upserts a junction and its link to `place_id` (0: none; a place not yet known is made, dead,
  // and links once it arrives).
  void UpsertJunction(uint64_t id, core::JunctionType type, const Eigen::Vector2d& position, uint64_t place_id);
  // Removes a node and every edge at it.
  void RemoveNode(NodeRef node);
  // Upserts an edge between two nodes. Until both ends are live (an edge announced before its
  // place) it waits, unused, and links when the second one arrives. A zero or negative length is
  // taken as the straight distance between the ends.
  void UpsertEdge(const EdgeUpdate& edge);
  void RemoveEdge(uint64_t edge_id);
  // Marks an edge blocked or open; false when there is no such edge.
  bool SetBlocked(uint64_t edge_id, bool blocked);
  // Edges `robot` may not use (too narrow, stairs, ...): replaces that robot's set.
  void SetRestrictions(const std::string& robot, std::set<uint64_t> edge_ids);

  // Lays every node's arcs out again in node order with little slack (after a bulk load; removals
  // do it themselves once most slots are empty). Indices stay.
  void Compact();

  std::optional<uint32_t> IndexOf(NodeRef node) const;
  std::optional<uint32_t> EdgeIndexOf(uint64_t edge_id) const;
  const std::vector<RouteNode>& nodes() const { return nodes_; }
  const std::vector<RouteEdge>& edges() const { return edges_; }
  // The arcs of node `index`, [first, last).
  const Arc* ArcsBegin(uint32_t index) const { return arcs_.data() + runs_[index].begin; }
  const Arc* ArcsEnd(uint32_t index) const { return arcs_.data() + runs_[index].begin + runs_[index].size; }
  // Category names by index; [0] is "" (unknown).
  const std::vector<std::string>& categories() const { return categories_; }
  std::optional<uint32_t> CategoryIndex(const std::string& name) const;
  const std::set<uint64_t>* RestrictionsOf(const std::string& robot) const;
  size_t live_nodes() const { return live_nodes_; }
  size_t live_edges() const { return live_edges_; }
  size_t blocked_edges() const { return blocked_edges_; }
  // The least cost-per-straight-metre of any edge ever stored (at most 1): the A* heuristic's
  // scale, so Euclidean distance times it never overestimates a route's length.
  double min_length_ratio() const { return min_length_ratio_; }
  // Arc slots held: live arcs plus slack and runs left behind by growth (compaction bounds it).
  size_t arc_slots() const { return arcs_.size(); }

 private:
  struct Run {
    uint32_t begin = 0, size = 0, capacity = 0;
  };
  uint32_t NodeIndex(NodeRef node);  // made dead when new
  void AddArc(uint32_t node, Arc arc);
  void RemoveArc(uint32_t node, uint32_t edge);
  void SetArcLength(uint32_t node, uint32_t edge, double length_m);
  void Unlink(uint32_t edge_index);
  void CompactIfSparse();
  void NoteMoved(uint32_t index);
  void BecameLive(uint32_t index);
  void ForgetWaiting(uint64_t edge_id);
  static uint64_t Key(NodeRef n) { return n.id << 1 | static_cast<uint64_t>(n.kind); }

  std::vector<RouteNode> nodes_;
  std::vector<Run> runs_;  // per node
  std::vector<Arc> arcs_;  // every node's run, contiguous
  size_t live_arcs_ = 0;
  std::vector<RouteEdge> edges_;
  std::vector<uint32_t> free_edges_;  // dead edge slots to reuse
  // Edges with an end not live yet, by id, and by that end's index.
  std::unordered_map<uint64_t, EdgeUpdate> waiting_;
  std::unordered_multimap<uint32_t, uint64_t> waiting_at_;
  std::unordered_map<uint64_t, uint32_t> node_index_;  // Key(ref) -> index, ids to indices at the boundary
  std::unordered_map<uint64_t, uint32_t> edge_index_;
  std::vector<std::string> categories_{""};
  std::unordered_map<std::string, std::set<uint64_t>> restrictions_;
  size_t live_nodes_ = 0, live_edges_ = 0, blocked_edges_ = 0;
  double min_length_ratio_ = 1.0;
};

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GRAPH_H_
