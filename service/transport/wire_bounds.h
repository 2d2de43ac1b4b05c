// The bounds of idl/placegraph.idl and the one description per message type of its bounded
// fields, from which DdsTransport checks every sample before a write (CheckWireBounds) and every
// sample it takes (CheckWireEnums), so a sample is refused with the same message whichever DDS
// carries it. The vendor adapters only copy fields.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "service/core/edge_queries.h"
#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/reply_cache.h"

namespace placegraph::transport {

// Sequence and string bounds of idl/placegraph.idl (kept equal to it by hand).
namespace idl {
inline constexpr size_t kIdLength = 64;        // string<64>: map, robot and client ids, category
inline constexpr size_t kTextLength = 256;     // string<256>: reject messages, map event details
inline constexpr size_t kInstructionLength = 128;  // RouteStep.instruction
inline constexpr size_t kMaxLandmarks = 100000;
inline constexpr size_t kMaxDescriptorBytes = 3200000;
inline constexpr size_t kMaxDetections = 1000;
inline constexpr size_t kMaxBeams = 4096;
inline constexpr size_t kMaxRobots = 1024;
inline constexpr size_t kMaxRejectCounts = 4096;
inline constexpr size_t kMaxMaps = 1024;
inline constexpr size_t kMaxUndecodable = 1024;  // MapQueryReply.undecodable
inline constexpr size_t kMaxKeyframes = 4096;
inline constexpr size_t kMaxPlaces = 4096;
inline constexpr size_t kMaxPlaceObjects = 80;
inline constexpr size_t kMaxPlaceNeighbours = 64;
inline constexpr size_t kMaxPlaceRobots = 32;
inline constexpr size_t kMaxStepObjects = 64;
inline constexpr size_t kMaxSteps = 64;
inline constexpr size_t kMaxPathJunctions = 64;
inline constexpr size_t kMaxHypotheses = 32;
inline constexpr size_t kMaxRouteSteps = 1024;
inline constexpr size_t kMaxRouteAvoid = 256;        // RouteRequest.avoid_nodes, avoid_edges
inline constexpr size_t kConfigKeyLength = 128;     // ConfigEntry.key
inline constexpr size_t kConfigValueLength = 1024;  // ConfigEntry.value
inline constexpr size_t kMaxConfigEntries = 1024;
inline constexpr size_t kMaxJunctions = 4096;        // JunctionsReply.junctions
inline constexpr size_t kMaxCorridorEdges = 8192;    // JunctionsReply.edges
inline constexpr size_t kMaxSnapshotChunkBytes = size_t{1} << 20;  // SnapshotReply.chunk, ImportRequest.chunk
inline constexpr size_t kMaxEdgeListings = 8192;     // EdgeReply.edges, EdgeReply.restrictions
inline constexpr size_t kMaxCategories = core::kMaxCategories;  // CategoryVector.probabilities, MapQueryRequest.categories

// Number of values of each IDL enum (RejectReason's is core::kRejectReasonCount).
inline constexpr uint32_t kTrackingStateCount = 3;
inline constexpr uint32_t kSampleKindCount = 6;  // through SAMPLE_EDGE_STATE, SAMPLE_CATEGORY_VECTOR
inline constexpr uint32_t kEntityKindCount = 4;
inline constexpr uint32_t kEventKindCount = 4;
inline constexpr uint32_t kErrorCodeCount = 8;
inline constexpr uint32_t kMapQueryKindCount = 6;
inline constexpr uint32_t kJunctionTypeCount = 5;
inline constexpr uint32_t kJunctionOriginCount = 4;
inline constexpr uint32_t kNodeKindCount = 2;
inline constexpr uint32_t kEdgeCommandCount = 5;
}  // namespace idl

// kInvalidArgument "<field> has N characters, the IDL allows at most <bound>" (or a NUL byte, which
// the CDR string would silently cut at), else OK.
Status CheckString(std::string_view field, const std::string& value, size_t bound);
// kInvalidArgument "<field> has N elements, the IDL allows at most <bound>", else OK.
Status CheckSequence(std::string_view field, size_t size, size_t bound);
// Core and IDL enums list the same values in the same order, so a value maps by its index; one at
// or beyond `count` (a peer built from a newer IDL, or garbage) is kInvalidArgument.
Status CheckEnum(std::string_view field, uint32_t value, uint32_t count);

// ReplyHeader.message of a reply with `status`: its message cut to the IDL's 256 characters and
// at any NUL (a human-readable text is better cut than lost with the whole reply).
std::string ReplyMessageOf(const Status& status);
// The status a ReplyHeader carries (its error code and message); a code this build does not
// know becomes kInternal naming the code.
Status ReplyStatusOf(uint32_t error_code, std::string message);

// The core value of a received IDL enum: values beyond the core enum's range stay out of range
// (so CheckWireEnums refuses them) instead of wrapping around into it.
template <typename CoreEnum>
CoreEnum EnumFromWire(uint32_t value) {
  return static_cast<CoreEnum>(std::min<uint32_t>(value, std::numeric_limits<uint8_t>::max()));
}

// ---------------------------------------------------------------- the bounded fields per type
// VisitWireFields(message, visitor) calls, in the order the checks run,
//   visitor.String(label, value, bound)     for each string<bound>,
//   visitor.Sequence(label, size, bound)    for each sequence<T, bound>,
//   visitor.Enum(label, value, count)       for each IDL enum of `count` values,
//   visitor.Each(label, elements, visit)    for sequences whose elements have bounded fields;
// `visit(element)` describes one element, whose errors the visitor prefixes with "label[i]: ".
// A new message type needs its overload here (and, if it is nested, its elements' too).

template <typename V>
void VisitWireFields(const core::Keyframe& m, V& v) {
  v.String("Keyframe.map_id", m.map_id, idl::kIdLength);
  v.String("Keyframe.robot_id", m.robot_id, idl::kIdLength);
  v.Sequence("Keyframe.landmark_ids", m.landmark_ids.size(), idl::kMaxLandmarks);
  v.Sequence("Keyframe.descriptors", m.descriptors.size(), idl::kMaxDescriptorBytes);
  v.Enum("Keyframe.tracking", m.tracking, idl::kTrackingStateCount);
}

template <typename V>
void VisitWireFields(const core::DetectionSet& m, V& v) {
  v.String("DetectionSet.map_id", m.map_id, idl::kIdLength);
  v.String("DetectionSet.robot_id", m.robot_id, idl::kIdLength);
  v.Sequence("DetectionSet.detections", m.detections.size(), idl::kMaxDetections);
}

template <typename V>
void VisitWireFields(const core::Scan& m, V& v) {
  v.String("Scan.map_id", m.map_id, idl::kIdLength);
  v.String("Scan.robot_id", m.robot_id, idl::kIdLength);
  v.Sequence("Scan.ranges_m", m.ranges_m.size(), idl::kMaxBeams);
  v.Sequence("Scan.qualities", m.qualities.size(), idl::kMaxBeams);
}

template <typename V>
void VisitWireFields(const core::LoopClosure& m, V& v) {
  v.String("LoopClosure.map_id", m.map_id, idl::kIdLength);
  v.String("LoopClosure.robot_id", m.robot_id, idl::kIdLength);
  v.String("LoopClosure.matched_robot_id", m.matched_robot_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::CategoryVector& m, V& v) {
  v.String("CategoryVector.map_id", m.map_id, idl::kIdLength);
  v.String("CategoryVector.robot_id", m.robot_id, idl::kIdLength);
  v.Sequence("CategoryVector.probabilities", m.probabilities.size(), idl::kMaxCategories);
}

template <typename V>
void VisitWireFields(const core::Ack& m, V& v) {
  v.String("Ack.map_id", m.map_id, idl::kIdLength);
  v.String("Ack.robot_id", m.robot_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::Reject& m, V& v) {
  v.String("Reject.map_id", m.map_id, idl::kIdLength);
  v.String("Reject.robot_id", m.robot_id, idl::kIdLength);
  v.Enum("Reject.kind", m.kind, idl::kSampleKindCount);
  v.Enum("Reject.reason", m.reason, core::kRejectReasonCount);
  v.String("Reject.message", m.message, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const core::MapEvent& m, V& v) {
  v.String("MapEvent.map_id", m.map_id, idl::kIdLength);
  v.Enum("MapEvent.entity", m.entity, idl::kEntityKindCount);
  v.Enum("MapEvent.kind", m.kind, idl::kEventKindCount);
  v.String("MapEvent.detail", m.detail, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const core::EdgeStateReport& m, V& v) {
  v.String("EdgeStateReport.map_id", m.map_id, idl::kIdLength);
  v.String("EdgeStateReport.robot_id", m.robot_id, idl::kIdLength);
  v.String("EdgeStateReport.reason", m.reason, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const Correlation& m, V& v) {
  v.String("RequestHeader.client_id", m.client_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::MapQueryRequest& m, V& v) {
  v.Enum("MapQueryRequest.kind", m.kind, idl::kMapQueryKindCount);
  v.String("MapQueryRequest.map_id", m.map_id, idl::kIdLength);
  v.String("MapQueryRequest.robot_id", m.robot_id, idl::kIdLength);
  v.Sequence("MapQueryRequest.categories", m.categories.size(), idl::kMaxCategories);
  v.Each("MapQueryRequest.categories", m.categories,
         [&v](const std::string& name) { v.String("category", name, idl::kIdLength); });
  v.Sequence("MapQueryRequest.category_prior", m.category_prior.size(), idl::kMaxCategories);
}

template <typename V>
void VisitWireFields(const core::RobotStatus& m, V& v) {
  v.String("RobotStatus.map_id", m.map_id, idl::kIdLength);
  v.String("RobotStatus.robot_id", m.robot_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::RejectCount& m, V& v) {
  v.String("RejectCount.robot_id", m.robot_id, idl::kIdLength);
  v.Enum("RejectCount.reason", m.reason, core::kRejectReasonCount);
}

template <typename V>
void VisitWireFields(const core::UndecodableCount& m, V& v) {
  v.String("UndecodableCount.writer", m.writer, idl::kIdLength);
  v.Enum("UndecodableCount.kind", m.kind, idl::kSampleKindCount);
  v.String("UndecodableCount.map_id", m.map_id, idl::kIdLength);
  v.String("UndecodableCount.robot_id", m.robot_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::MapInfo& m, V& v) {
  v.String("MapInfo.map_id", m.map_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::KeyframeInfo& m, V& v) {
  v.String("KeyframeInfo.robot_id", m.robot_id, idl::kIdLength);
  v.Enum("KeyframeInfo.tracking", m.tracking, idl::kTrackingStateCount);
}

template <typename V>
void VisitWireFields(const core::PlaceInfo& m, V& v) {
  v.String("PlaceInfo.category", m.category, idl::kIdLength);
  v.Sequence("PlaceInfo.objects", m.objects.size(), idl::kMaxPlaceObjects);
  v.Sequence("PlaceInfo.neighbours", m.neighbours.size(), idl::kMaxPlaceNeighbours);
  v.Sequence("PlaceInfo.robots", m.robots.size(), idl::kMaxPlaceRobots);
  v.Each("PlaceInfo.robots", m.robots,
         [&v](const std::string& robot) { v.String("robot id", robot, idl::kIdLength); });
}

template <typename V>
void VisitWireFields(const core::MapQueryReply& m, V& v) {
  v.Sequence("MapQueryReply.robots", m.robots.size(), idl::kMaxRobots);
  v.Sequence("MapQueryReply.reject_counts", m.reject_counts.size(), idl::kMaxRejectCounts);
  v.Sequence("MapQueryReply.maps", m.maps.size(), idl::kMaxMaps);
  v.Sequence("MapQueryReply.keyframes", m.keyframes.size(), idl::kMaxKeyframes);
  v.Sequence("MapQueryReply.places", m.places.size(), idl::kMaxPlaces);
  v.Sequence("MapQueryReply.undecodable", m.undecodable.size(), idl::kMaxUndecodable);
  const auto nested = [&v](const auto& element) { VisitWireFields(element, v); };
  v.Each("MapQueryReply.undecodable", m.undecodable, nested);
  v.Each("MapQueryReply.robots", m.robots, nested);
  v.Each("MapQueryReply.reject_counts", m.reject_counts, nested);
  v.Each("MapQueryReply.maps", m.maps, nested);
  v.Each("MapQueryReply.keyframes", m.keyframes, nested);
  v.Each("MapQueryReply.places", m.places, nested);
}

template <typename V>
void VisitWireFields(const core::ObservedStep& m, V& v) {
  v.Enum("ObservedStep.junction", m.junction, idl::kJunctionTypeCount);
  v.Sequence("ObservedStep.objects", m.objects.size(), idl::kMaxStepObjects);
}

template <typename V>
void VisitWireFields(const core::LocalizeRequest& m, V& v) {
  v.String("LocalizeRequest.map_id", m.map_id, idl::kIdLength);
  v.String("LocalizeRequest.robot_id", m.robot_id, idl::kIdLength);
  v.Enum("LocalizeRequest.first_junction", m.first_junction, idl::kJunctionTypeCount);
  v.Sequence("LocalizeRequest.steps", m.steps.size(), idl::kMaxSteps);
  v.Each("LocalizeRequest.steps", m.steps, [&v](const auto& step) { VisitWireFields(step, v); });
}

template <typename V>
void VisitWireFields(const core::PathHypothesis& m, V& v) {
  v.Sequence("PathHypothesis.junction_ids", m.junction_ids.size(), idl::kMaxPathJunctions);
}

template <typename V>
void VisitWireFields(const core::LocalizeReply& m, V& v) {
  v.Sequence("LocalizeReply.hypotheses", m.hypotheses.size(), idl::kMaxHypotheses);
  v.Each("LocalizeReply.hypotheses", m.hypotheses,
         [&v](const auto& hypothesis) { VisitWireFields(hypothesis, v); });
  v.Enum("LocalizeReply.error", m.error, core::kLocalizeErrorCount);
}

template <typename V>
void VisitWireFields(const core::RouteRequest& m, V& v) {
  v.String("RouteRequest.map_id", m.map_id, idl::kIdLength);
  v.String("RouteRequest.robot_id", m.robot_id, idl::kIdLength);
  v.Enum("RouteRequest.from_kind", m.from_kind, idl::kNodeKindCount);
  v.Enum("RouteRequest.to_kind", m.to_kind, idl::kNodeKindCount);
  v.Enum("RouteRequest.from_by", m.from_by, core::kRouteEndKindCount);
  v.Enum("RouteRequest.to_by", m.to_by, core::kRouteEndKindCount);
  v.String("RouteRequest.to_category", m.to_category, idl::kIdLength);
  v.Sequence("RouteRequest.avoid_nodes", m.avoid_nodes.size(), idl::kMaxRouteAvoid);
  v.Each("RouteRequest.avoid_nodes", m.avoid_nodes,
         [&v](const auto& n) { v.Enum("RouteNodeRef.kind", n.kind, idl::kNodeKindCount); });
  v.Sequence("RouteRequest.avoid_edges", m.avoid_edges.size(), idl::kMaxRouteAvoid);
  v.Enum("RouteRequest.cost", m.cost, core::kRouteCostCount);
}

template <typename V>
void VisitWireFields(const core::RouteStep& m, V& v) {
  v.Enum("RouteStep.kind", m.kind, idl::kNodeKindCount);
  v.String("RouteStep.instruction", m.instruction, idl::kInstructionLength);
}

template <typename V>
void VisitWireFields(const core::RouteReply& m, V& v) {
  v.Sequence("RouteReply.steps", m.steps.size(), idl::kMaxRouteSteps);
  v.Each("RouteReply.steps", m.steps, [&v](const auto& step) { VisitWireFields(step, v); });
  v.Enum("RouteReply.error", m.error, core::kRouteErrorCount);
}

template <typename V>
void VisitWireFields(const core::ConfigRequest&, V&) {}  // the header only

template <typename V>
void VisitWireFields(const core::ConfigEntry& m, V& v) {
  v.String("ConfigEntry.key", m.key, idl::kConfigKeyLength);
  v.String("ConfigEntry.value", m.value, idl::kConfigValueLength);
  v.String("ConfigEntry.comment", m.comment, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const core::ConfigReply& m, V& v) {
  v.Sequence("ConfigReply.entries", m.entries.size(), idl::kMaxConfigEntries);
  v.Each("ConfigReply.entries", m.entries, [&v](const auto& entry) { VisitWireFields(entry, v); });
}

template <typename V>
void VisitWireFields(const core::JunctionsRequest& m, V& v) {
  v.String("JunctionsRequest.map_id", m.map_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::JunctionInfo& m, V& v) {
  v.Enum("JunctionInfo.type", m.type, idl::kJunctionTypeCount);
  v.Enum("JunctionInfo.origin", m.origin, idl::kJunctionOriginCount);
}

template <typename V>
void VisitWireFields(const core::JunctionsReply& m, V& v) {
  v.Sequence("JunctionsReply.junctions", m.junctions.size(), idl::kMaxJunctions);
  v.Sequence("JunctionsReply.edges", m.edges.size(), idl::kMaxCorridorEdges);
  v.Each("JunctionsReply.junctions", m.junctions, [&v](const auto& junction) { VisitWireFields(junction, v); });
}

template <typename V>
void VisitWireFields(const core::SnapshotRequest& m, V& v) {
  v.String("SnapshotRequest.map_id", m.map_id, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::SnapshotReply& m, V& v) {
  v.Sequence("SnapshotReply.chunk", m.chunk.size(), idl::kMaxSnapshotChunkBytes);
}

template <typename V>
void VisitWireFields(const core::ImportRequest& m, V& v) {
  v.String("ImportRequest.map_id", m.map_id, idl::kIdLength);
  v.Sequence("ImportRequest.chunk", m.chunk.size(), idl::kMaxSnapshotChunkBytes);
}

template <typename V>
void VisitWireFields(const core::ImportReply&, V&) {}  // numbers only

template <typename V>
void VisitWireFields(const core::PriorJunction& m, V& v) {
  v.Enum("PriorJunction.type", m.type, idl::kJunctionTypeCount);
}

template <typename V>
void VisitWireFields(const core::ImportPriorRequest& m, V& v) {
  v.String("ImportPriorRequest.map_id", m.map_id, idl::kIdLength);
  v.String("ImportPriorRequest.source", m.source, idl::kTextLength);
  v.Sequence("ImportPriorRequest.junctions", m.junctions.size(), idl::kMaxJunctions);
  v.Sequence("ImportPriorRequest.corridors", m.corridors.size(), idl::kMaxCorridorEdges);
  v.Each("ImportPriorRequest.junctions", m.junctions, [&v](const auto& junction) { VisitWireFields(junction, v); });
}

template <typename V>
void VisitWireFields(const core::ImportPriorReply&, V&) {}

template <typename V>
void VisitWireFields(const core::EdgeRequest& m, V& v) {
  v.String("EdgeRequest.map_id", m.map_id, idl::kIdLength);
  v.Enum("EdgeRequest.command", m.command, idl::kEdgeCommandCount);
  v.String("EdgeRequest.robot_id", m.robot_id, idl::kIdLength);
  v.String("EdgeRequest.reason", m.reason, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const core::EdgeListing& m, V& v) {
  v.Enum("EdgeListing.from_kind", m.from_kind, idl::kNodeKindCount);
  v.Enum("EdgeListing.to_kind", m.to_kind, idl::kNodeKindCount);
  v.String("EdgeListing.reason", m.reason, idl::kTextLength);
  v.String("EdgeListing.changed_by", m.changed_by, idl::kIdLength);
}

template <typename V>
void VisitWireFields(const core::EdgeRestrictionInfo& m, V& v) {
  v.String("EdgeRestrictionInfo.robot_id", m.robot_id, idl::kIdLength);
  v.String("EdgeRestrictionInfo.reason", m.reason, idl::kTextLength);
}

template <typename V>
void VisitWireFields(const core::EdgeReply& m, V& v) {
  v.Sequence("EdgeReply.edges", m.edges.size(), idl::kMaxEdgeListings);
  v.Sequence("EdgeReply.restrictions", m.restrictions.size(), idl::kMaxEdgeListings);
  v.Each("EdgeReply.edges", m.edges, [&v](const auto& edge) { VisitWireFields(edge, v); });
  v.Each("EdgeReply.restrictions", m.restrictions, [&v](const auto& r) { VisitWireFields(r, v); });
}

// ---------------------------------------------------------------- the checks derived from them

// A visitor of VisitWireFields that keeps the first broken rule. With `enums_only` it checks the
// enum ranges alone: what a reader must refuse (Cyclone drops over-long samples itself, and Fast
// DDS reads them; the daemon then rejects them by reason, e.g. too_many_landmarks).
class WireCheck {
 public:
  explicit WireCheck(bool enums_only) : enums_only_(enums_only) {}

  void String(std::string_view label, const std::string& value, size_t bound) {
    if (!enums_only_ && status_.ok()) status_ = CheckString(label, value, bound);
  }
  void Sequence(std::string_view label, size_t size, size_t bound) {
    if (!enums_only_ && status_.ok()) status_ = CheckSequence(label, size, bound);
  }
  template <typename CoreEnum>
  void Enum(std::string_view label, CoreEnum value, uint32_t count) {
    if (status_.ok()) status_ = CheckEnum(label, static_cast<uint32_t>(value), count);
  }
  template <typename T, typename Visit>
  void Each(std::string_view label, const std::vector<T>& elements, Visit visit) {
    for (size_t i = 0; i < elements.size() && status_.ok(); ++i) {
      visit(elements[i]);
      if (!status_.ok()) PrefixElement(label, i);
    }
  }

  const Status& status() const { return status_; }

 private:
  void PrefixElement(std::string_view label, size_t index);

  const bool enums_only_;
  Status status_;
};

// kInvalidArgument naming the first field over its IDL bound (or an enum outside the IDL), else
// OK: what a writer must refuse before anything is sent.
template <typename Core>
Status CheckWireBounds(const Core& message) {
  WireCheck check(/*enums_only=*/false);
  VisitWireFields(message, check);
  return check.status();
}

// kInvalidArgument naming the first enum outside the IDL's list (a peer built from a newer IDL,
// or garbage), else OK: what a reader must drop (or, for a request, answer with an error).
template <typename Core>
Status CheckWireEnums(const Core& message) {
  WireCheck check(/*enums_only=*/true);
  VisitWireFields(message, check);
  return check.status();
}

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_
