// Request and reply types of the query services (map_query, localize, route, config, junctions,
// snapshot, import),
// vendor-neutral.
// Correlation (client id, sequence number) is the transport's business and is not here.
#ifndef PLACEGRAPH_SERVICE_CORE_QUERIES_H_
#define PLACEGRAPH_SERVICE_CORE_QUERIES_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/pose.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"

namespace placegraph::core {

// ---------------------------------------------------------------- map_query

enum class MapQueryKind : uint8_t {
  kStatus = 0, kListMaps, kCreateMap, kListKeyframes, kListPlaces, kGetPlace,
};

struct MapQueryRequest {
  MapQueryKind kind = MapQueryKind::kStatus;
  std::string map_id;
  std::string robot_id;
  uint64_t entity_id = 0;
  uint32_t limit = 0;  // 0: the service's default
  // kCreateMap: the map's place categories (empty: the default list) and their prior (empty: uniform).
  std::vector<std::string> categories;
  std::vector<double> category_prior;
};

struct RobotStatus {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframes_stored = 0;
  uint64_t last_keyframe_id = 0;
  uint64_t rejects = 0;
  double ingest_rate_hz = 0.0;
  int64_t last_seen_ns = 0;
};

struct RejectCount {
  std::string robot_id;
  RejectReason reason = RejectReason::kNone;
  uint64_t count = 0;
};

// Samples one DDS writer sent that the service could not decode (status).
struct UndecodableCount {
  std::string writer;  // GUID, 32 hex digits
  SampleKind kind = SampleKind::kKeyframe;
  std::string map_id;    // what its last decodable sample announced; empty when none
  std::string robot_id;
  uint64_t count = 0;
};

struct MapInfo {
  std::string map_id;
  int64_t created_ns = 0;
  uint64_t keyframes = 0;
  uint64_t robots = 0;
  uint64_t places = 0;
  uint64_t junctions = 0;
  uint64_t edges = 0;
};

struct KeyframeInfo {
  std::string robot_id;
  uint64_t keyframe_id = 0;
  int64_t stamp_ns = 0;
  Pose pose;
  TrackingState tracking = TrackingState::kOk;
  uint64_t place_id = 0;
  uint32_t landmarks = 0;
  uint32_t detections = 0;
};

// One class of a place's object histogram (360ST Fig. 7-8).
struct ObjectCount {
  uint16_t class_id = 0;
  uint32_t count = 0;      // the most any one of the place's keyframes saw
  uint32_t sightings = 0;  // the place's keyframes that saw it (1: maybe a false detection)
  bool operator==(const ObjectCount&) const = default;
};

struct PlaceInfo {
  uint64_t place_id = 0;
  std::string category;
  uint32_t keyframes = 0;
  double centroid_x = 0, centroid_y = 0;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  uint64_t merged_into_id = 0;
  std::vector<ObjectCount> objects;  // by count, largest first
  std::vector<uint64_t> neighbours;  // a reply lists the first transport::idl::kMaxPlaceNeighbours
  std::vector<std::string> robots;   // a reply lists the first transport::idl::kMaxPlaceRobots
  // All of them, listed or not: a corridor can have more neighbours than one reply lists. Set by
  // the daemon's reply; 0 in what the store returns.
  uint32_t neighbour_count = 0;
  uint32_t robot_count = 0;
  // The classifier vectors the category was filtered from (0: guessed from objects and shape) and
  // its posterior probability.
  uint32_t category_vectors = 0;
  float category_probability = 0.f;
};

struct MapQueryReply {
  Status status;
  int64_t service_time_ns = 0;
  double uptime_s = 0.0;
  uint64_t keyframes_total = 0;
  uint64_t rejects_total = 0;
  std::vector<RobotStatus> robots;
  std::vector<RejectCount> reject_counts;
  std::vector<MapInfo> maps;
  std::vector<KeyframeInfo> keyframes;
  std::vector<PlaceInfo> places;
  // Status: how many robots and (robot, reason) reject pairs there are, listed or not (a reply
  // lists the most recently seen robots and the largest counts that fit the IDL). Set by the daemon.
  uint32_t robot_count = 0;
  uint32_t reject_pair_count = 0;
  // Status: undecodable samples in all, and per writer (the most recent writers first).
  uint64_t undecodable_total = 0;
  std::vector<UndecodableCount> undecodable;
  // Status: the daemon's resident memory, what waits for keyframes, and the mapping backlog.
  uint64_t resident_bytes = 0;
  uint64_t pending_samples = 0;
  uint64_t pending_bytes = 0;
  uint64_t mapping_queue = 0;
};

// ---------------------------------------------------------------- localize
// Localization on the junction layer (topological-localization-edge-weights, Eq. 1-5): which path
// of the map the robot just travelled, ranked by the evaluation function W (README "Localize").

enum class JunctionType : uint8_t { kNone = 0, kEnd, kT, kL, kCross };

// An object the robot saw on one travelled segment, placed as the map's edge objects are.
struct ObservedObject {
  uint16_t class_id = 0;
  float d_e_m = 0.f;      // perpendicular to the direction of travel, left positive
  float d_n_m = 0.f;      // along the segment, from the node it started at (or where travel began)
  int8_t visibility = 0;  // unused in a request: an observation is always in the travelled direction
};

// One travelled segment: from the previous node (or where the robot started) to the next node.
struct ObservedStep {
  JunctionType junction = JunctionType::kNone;  // Td: type detected at the segment's end; kNone on
                                                // the last step: the robot is still inside the edge
  float turn_rad = 0.f;      // heading change at that end node, into the next segment, left positive
  float travelled_m = 0.f;   // length travelled along the segment
  std::vector<ObservedObject> objects;  // seen along it, in the travelled direction
};

// Why a localize request failed, beside the reply's Status.
enum class LocalizeError : uint8_t {
  kNone = 0, kUnknownMap, kEmptyPath, kBadValue, kTooLong, kNoJunctionLayer, kBadRequest,
};
inline constexpr int kLocalizeErrorCount = 7;

struct LocalizeRequest {
  std::string map_id;
  std::string robot_id;
  bool first_node_detected = false;                   // true: Eq. 3 (started at a node); false: Eq. 1
  JunctionType first_junction = JunctionType::kNone;  // Td of that first node, when detected
  std::vector<ObservedStep> steps;                    // oldest first
  uint32_t max_hypotheses = 0;                        // top-k; 0 means the service's default
};

struct PathHypothesis {
  // The path's junctions in travel order. When the first node was not detected the first id is
  // α_0, the junction behind the robot's start on the edge it started inside.
  std::vector<uint64_t> junction_ids;
  double weight = 0.0;     // W (Eq. 1 or Eq. 3), in [0, 1], higher is better
  uint64_t edge_id = 0;    // corridor edge (CorridorEdgeInfo::edge_id) the robot is on now
  double along_m = 0.0;    // how far along that edge from junction_ids[size - 2] it is now
  double x = 0.0, y = 0.0; // that position in the map frame
};

struct LocalizeReply {
  Status status;
  LocalizeError error = LocalizeError::kNone;
  std::vector<PathHypothesis> hypotheses;  // best first
};

// ---------------------------------------------------------------- route

enum class NodeKind : uint8_t { kPlace = 0, kJunction };
inline constexpr uint16_t kNoObjectClass = 0xFFFF;

// How a route request names an end (README "Routes"): a node by id, a pose snapped to the place
// or junction holding it, and (the goal only) the nearest place of a category or with an object class.
enum class RouteEndKind : uint8_t { kNode = 0, kPose, kCategory, kObjectClass };
inline constexpr int kRouteEndKindCount = 4;

// What a route costs: length (m), expected traversal time (s), or localizability (needs the
// localization layer, issue 20: refused with kCostUnavailable until it exists).
enum class RouteCost : uint8_t { kLength = 0, kTime, kLocalizable };
inline constexpr int kRouteCostCount = 3;

// Why a route request failed, beside the reply's Status (same order as the IDL's RouteError).
enum class RouteError : uint8_t {
  kNone = 0, kNoRoute, kUnknownNode, kUnknownMap, kBadPose, kUnknownCategory, kUnknownClass,
  kCostUnavailable, kBadRequest,
};
inline constexpr int kRouteErrorCount = 9;

struct RouteNodeRef {
  NodeKind kind = NodeKind::kPlace;
  uint64_t id = 0;
  bool operator==(const RouteNodeRef&) const = default;
};

struct RouteRequest {
  std::string map_id;
  std::string robot_id;  // its restrictions apply; empty: none
  NodeKind from_kind = NodeKind::kPlace;
  uint64_t from_id = 0;
  NodeKind to_kind = NodeKind::kPlace;
  uint64_t to_id = 0;
  uint16_t to_class = kNoObjectClass;  // to_by kObjectClass: the COCO class id
  bool avoid_blocked = true;
  // v2 (README "Routes"):
  RouteEndKind from_by = RouteEndKind::kNode;  // kNode or kPose
  double from_x = 0, from_y = 0;               // from_by kPose, map frame
  RouteEndKind to_by = RouteEndKind::kNode;
  double to_x = 0, to_y = 0;                   // to_by kPose
  std::string to_category;                     // to_by kCategory ("kitchen")
  std::vector<RouteNodeRef> avoid_nodes;       // never entered (the ends excepted)
  std::vector<uint64_t> avoid_edges;           // stored edge ids never used
  RouteCost cost = RouteCost::kLength;
};

struct RouteStep {
  NodeKind kind = NodeKind::kPlace;
  uint64_t node_id = 0;
  double x = 0, y = 0;
  double length_m = 0;      // of the edge leading to this node (0 for the first)
  std::string instruction;  // "at T junction 12 turn left", "8.4 m to the kitchen (place 3)"
  uint64_t edge_id = 0;     // the edge leading to this node (0 for the first)
};

struct RouteReply {
  Status status;
  double length_m = 0;
  std::vector<RouteStep> steps;
  RouteError error = RouteError::kNone;
  double cost = 0;  // in the request's cost unit: m for length, s for time
};

// ---------------------------------------------------------------- config

// The options the service runs with; the request asks for all of them.
struct ConfigRequest {};

struct ConfigEntry {
  std::string key;      // config-file key
  std::string value;    // as the config file spells it
  std::string comment;  // one line
  bool operator==(const ConfigEntry&) const = default;
};

struct ConfigReply {
  Status status;
  std::vector<ConfigEntry> entries;  // in --print-config order
};

// ---------------------------------------------------------------- junctions

// The junction layer of one map: its junctions and the corridor edges between them.
struct JunctionsRequest {
  std::string map_id;
};

// Where a junction of the layer comes from: robots' scans, or a prior imported from the
// building's grid (placegraph import-grid) that robots have not seen, have seen as it is, or have
// seen as another type.
enum class JunctionOrigin : uint8_t { kObserved = 0, kPrior, kConfirmed, kContradicted };

struct JunctionInfo {
  uint64_t junction_id = 0;
  JunctionType type = JunctionType::kNone;  // END, T, L or CROSS
  double x = 0, y = 0;                      // cluster centroid
  uint32_t observations = 0;
  uint64_t place_id = 0;  // the place it lies in; 0: none
  JunctionOrigin origin = JunctionOrigin::kObserved;
  uint64_t matched_id = 0;  // a prior junction: the observed one that confirmed or contradicted it; 0: none
  bool operator==(const JunctionInfo&) const = default;
};

struct CorridorEdgeInfo {
  uint64_t edge_id = 0;
  uint64_t from_id = 0;  // junction ids, from < to
  uint64_t to_id = 0;
  double length_m = 0;
  double heading_change_rad = 0;  // heading at `to` minus heading at `from`
  uint32_t traversals = 0;
  double width_m = 0;  // a prior corridor's narrowest width; 0: not known (observed edges)
  bool operator==(const CorridorEdgeInfo&) const = default;
};

// An object on a corridor edge, a sub-node of topological-localization-edge-weights §3: placed
// from detections by triangulating two bearings (Fig. 4), refined by every pass, faded when unseen.
struct EdgeObject {
  uint64_t object_id = 0;           // stable within the map, never reused
  uint64_t edge_id = 0;             // the corridor edge holding it (CorridorEdgeInfo::edge_id)
  uint16_t class_id = 0;            // COCO class
  uint64_t reference_junction = 0;  // the edge's from_id: d_n is measured from it
  double d_n_m = 0;                 // signed, along the edge from the reference junction
  double d_e_m = 0;                 // signed, perpendicular; left of reference -> other end positive
  int8_t visibility = 0;            // 1: seen only travelling away from the reference, -1: only towards it, 0: both
  uint32_t observations = 0;        // passes that saw it
  uint32_t missed_passes = 0;       // passes along its edge since it was last seen (it fades)
  bool operator==(const EdgeObject&) const = default;
};

struct JunctionsReply {
  Status status;
  std::vector<JunctionInfo> junctions;  // by id; a reply lists the first transport::idl::kMaxJunctions
  std::vector<CorridorEdgeInfo> edges;  // by id; the first transport::idl::kMaxCorridorEdges
  uint32_t junction_count = 0;          // all of them, listed or not (set by the daemon)
  uint32_t edge_count = 0;
};

// ---------------------------------------------------------------- snapshot, import

// One chunk of a map snapshot (placegraph export --format snapshot).
struct SnapshotRequest {
  std::string map_id;
  uint64_t snapshot_id = 0;  // 0: take a new snapshot; else one a reply named
  uint32_t chunk_index = 0;
};

struct SnapshotReply {
  Status status;
  uint64_t snapshot_id = 0;
  uint64_t total_bytes = 0;
  uint32_t chunk_count = 0;
  uint32_t chunk_index = 0;
  std::vector<uint8_t> chunk;  // transport::idl::kMaxSnapshotChunkBytes at most
};

// One chunk of a map snapshot to restore as a new map (placegraph import), sent in order.
struct ImportRequest {
  std::string map_id;      // the new map
  uint64_t upload_id = 0;  // the same for every chunk of one file
  uint32_t chunk_index = 0;
  uint32_t chunk_count = 0;
  uint64_t total_bytes = 0;
  std::vector<uint8_t> chunk;
};

struct ImportReply {
  Status status;
  uint32_t chunks_received = 0;
  bool imported = false;  // the last chunk came and the map is stored
  uint32_t places = 0;
  uint32_t junctions = 0;
  uint64_t keyframes = 0;
};

// ---------------------------------------------------------------- prior junctions

// A building's forks detected offline from its grid (placegraph import-grid), stored as the map's
// prior junction layer; it replaces the map's earlier prior. The map is created when missing.
struct PriorJunction {
  JunctionType type = JunctionType::kNone;  // END, T, L or CROSS
  double x = 0, y = 0;                      // map frame, metres
  bool operator==(const PriorJunction&) const = default;
};

struct PriorCorridor {
  uint32_t from_index = 0;  // indices into ImportPriorRequest::junctions, from < to
  uint32_t to_index = 0;
  double length_m = 0;      // the shortest way between them through the grid's free space
  double width_m = 0;       // the narrowest width along it
  bool operator==(const PriorCorridor&) const = default;
};

struct ImportPriorRequest {
  std::string map_id;
  std::string source;  // what it was made from ("building.yaml"), shown to users
  std::vector<PriorJunction> junctions;
  std::vector<PriorCorridor> corridors;
};

struct ImportPriorReply {
  Status status;
  uint32_t junctions = 0;  // stored
  uint32_t corridors = 0;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_QUERIES_H_
