// The query services' conversions (conversions.h): requests, replies and their headers.
#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/wire_fields.h"

namespace placegraph::transport::cyclonedds {
namespace {

using namespace wire;

template <typename In, typename Out>
void CopyRobotStatusNumbers(const In& in, Out& out) {
  out.keyframes_stored = in.keyframes_stored;
  out.last_keyframe_id = in.last_keyframe_id;
  out.rejects = in.rejects;
  out.ingest_rate_hz = in.ingest_rate_hz;
  out.last_seen_ns = in.last_seen_ns;
}

template <typename In, typename Out>
void CopyMapInfoNumbers(const In& in, Out& out) {
  out.created_ns = in.created_ns;
  out.keyframes = in.keyframes;
  out.robots = in.robots;
  out.places = in.places;
  out.junctions = in.junctions;
  out.edges = in.edges;
}

template <typename In, typename Out>
void CopyKeyframeInfoNumbers(const In& in, Out& out) {
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.place_id = in.place_id;
  out.landmarks = in.landmarks;
  out.detections = in.detections;
}

template <typename In, typename Out>
void CopyPlaceInfoNumbers(const In& in, Out& out) {
  out.place_id = in.place_id;
  out.keyframes = in.keyframes;
  out.centroid_x = in.centroid_x;
  out.centroid_y = in.centroid_y;
  out.min_x = in.min_x;
  out.min_y = in.min_y;
  out.max_x = in.max_x;
  out.max_y = in.max_y;
  out.merged_into_id = in.merged_into_id;
  out.neighbour_count = in.neighbour_count;
  out.robot_count = in.robot_count;
  out.category_vectors = in.category_vectors;
  out.category_probability = in.category_probability;
}

// A hypothesis' W and the robot's position on its last edge.
template <typename In, typename Out>
void CopyPathPosition(const In& in, Out& out) {
  out.weight = in.weight;
  out.edge_id = in.edge_id;
  out.along_m = in.along_m;
  out.x = in.x;
  out.y = in.y;
}

template <typename In, typename Out>
void CopyClassCount(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.count = in.count;
  out.sightings = in.sightings;
}

template <typename In, typename Out>
void CopyReplyTotals(const In& in, Out& out) {
  out.service_time_ns = in.service_time_ns;
  out.uptime_s = in.uptime_s;
  out.keyframes_total = in.keyframes_total;
  out.rejects_total = in.rejects_total;
  out.robot_count = in.robot_count;
  out.reject_pair_count = in.reject_pair_count;
  out.undecodable_total = in.undecodable_total;
  out.resident_bytes = in.resident_bytes;
  out.pending_samples = in.pending_samples;
  out.pending_bytes = in.pending_bytes;
  out.mapping_queue = in.mapping_queue;
}

template <typename In, typename Out>
void CopyObservedObject(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.d_e_m = in.d_e_m;
  out.d_n_m = in.d_n_m;
  out.visibility = static_cast<decltype(out.visibility)>(in.visibility);  // char <-> int8_t
}

template <typename In, typename Out>
void CopyRouteStepNumbers(const In& in, Out& out) {
  out.node_id = in.node_id;
  out.x = in.x;
  out.y = in.y;
  out.length_m = in.length_m;
  out.edge_id = in.edge_id;
}

template <typename In, typename Out>
void CopyRouteRequestNumbers(const In& in, Out& out) {
  out.from_id = in.from_id;
  out.to_id = in.to_id;
  out.to_class = in.to_class;
  out.avoid_blocked = in.avoid_blocked;
  out.from_x = in.from_x;
  out.from_y = in.from_y;
  out.to_x = in.to_x;
  out.to_y = in.to_y;
}

template <typename In, typename Out>
void CopyJunctionNumbers(const In& in, Out& out) {
  out.junction_id = in.junction_id;
  out.x = in.x;
  out.y = in.y;
  out.observations = in.observations;
  out.place_id = in.place_id;
  out.matched_id = in.matched_id;
}

template <typename In, typename Out>
void CopyCorridorEdge(const In& in, Out& out) {
  out.edge_id = in.edge_id;
  out.from_id = in.from_id;
  out.to_id = in.to_id;
  out.length_m = in.length_m;
  out.heading_change_rad = in.heading_change_rad;
  out.traversals = in.traversals;
  out.width_m = in.width_m;
}

}  // namespace

void ToWire(const core::MapQueryRequest& in, placegraph_msg_MapQueryRequest& out, WireBuffers& buffers) {
  out.kind = ToEnum<placegraph_msg_MapQueryKind>(in.kind);
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.entity_id = in.entity_id;
  out.limit = in.limit;
  ToWireEach(in.categories, out.categories, buffers,
             [](const std::string& name, placegraph_msg_CategoryName& w) { CopyString(name, w); });
  Lend(in.category_prior, out.category_prior);
}

void FromWire(const placegraph_msg_MapQueryRequest& in, core::MapQueryRequest& out) {
  out = {Enum<core::MapQueryKind>(in.kind), Text(in.map_id), Text(in.robot_id), in.entity_id,
         in.limit};
  FromWireEach(in.categories, out.categories,
               [](const placegraph_msg_CategoryName& w, std::string& name) { name = Text(w); });
  Copy(in.category_prior, out.category_prior);
}

void ToWire(const core::MapQueryReply& in, placegraph_msg_MapQueryReply& out,
            WireBuffers& buffers) {
  CopyReplyTotals(in, out);
  ToWireEach(in.undecodable, out.undecodable, buffers,
             [](const core::UndecodableCount& c, placegraph_msg_UndecodableCount& w) {
               CopyString(c.writer, w.writer);
               w.kind = ToEnum<placegraph_msg_SampleKind>(c.kind);
               CopyString(c.map_id, w.map_id);
               CopyString(c.robot_id, w.robot_id);
               w.count = c.count;
             });
  ToWireEach(in.robots, out.robots, buffers,
             [](const core::RobotStatus& r, placegraph_msg_RobotStatus& w) {
               CopyString(r.map_id, w.map_id);
               CopyString(r.robot_id, w.robot_id);
               CopyRobotStatusNumbers(r, w);
             });
  ToWireEach(in.reject_counts, out.reject_counts, buffers,
             [](const core::RejectCount& c, placegraph_msg_RejectCount& w) {
               CopyString(c.robot_id, w.robot_id);
               w.reason = ToEnum<placegraph_msg_RejectReason>(c.reason);
               w.count = c.count;
             });
  ToWireEach(in.maps, out.maps, buffers, [](const core::MapInfo& m, placegraph_msg_MapInfo& w) {
    CopyString(m.map_id, w.map_id);
    CopyMapInfoNumbers(m, w);
  });
  ToWireEach(in.keyframes, out.keyframes, buffers,
             [](const core::KeyframeInfo& k, placegraph_msg_KeyframeInfo& w) {
               CopyString(k.robot_id, w.robot_id);
               w.tracking = ToEnum<placegraph_msg_TrackingState>(k.tracking);
               CopyKeyframeInfoNumbers(k, w);
               ToWire(k.pose, w.pose);
             });
  ToWireEach(in.places, out.places, buffers,
             [&buffers](const core::PlaceInfo& p, placegraph_msg_PlaceInfo& w) {
               CopyString(p.category, w.category);
               CopyPlaceInfoNumbers(p, w);
               Lend(p.neighbours, w.neighbours);
               ToWireEach(p.objects, w.objects, buffers,
                          CopyClassCount<core::ObjectCount, placegraph_msg_ClassCount>);
               ToWireEach(p.robots, w.robots, buffers,
                          [](const std::string& r, placegraph_msg_RobotId& id) {
                            CopyString(r, id);
                          });
             });
}

void FromWire(const placegraph_msg_MapQueryReply& in, core::MapQueryReply& out) {
  CopyReplyTotals(in, out);
  FromWireEach(in.undecodable, out.undecodable,
               [](const placegraph_msg_UndecodableCount& w, core::UndecodableCount& c) {
                 c = {Text(w.writer), Enum<core::SampleKind>(w.kind), Text(w.map_id),
                      Text(w.robot_id), w.count};
               });
  FromWireEach(in.robots, out.robots, [](const placegraph_msg_RobotStatus& w, core::RobotStatus& r) {
    r.map_id = Text(w.map_id);
    r.robot_id = Text(w.robot_id);
    CopyRobotStatusNumbers(w, r);
  });
  FromWireEach(in.reject_counts, out.reject_counts,
               [](const placegraph_msg_RejectCount& w, core::RejectCount& c) {
                 c = {Text(w.robot_id), Enum<core::RejectReason>(w.reason), w.count};
               });
  FromWireEach(in.maps, out.maps, [](const placegraph_msg_MapInfo& w, core::MapInfo& m) {
    m.map_id = Text(w.map_id);
    CopyMapInfoNumbers(w, m);
  });
  FromWireEach(in.keyframes, out.keyframes,
               [](const placegraph_msg_KeyframeInfo& w, core::KeyframeInfo& k) {
                 k.robot_id = Text(w.robot_id);
                 k.tracking = Enum<core::TrackingState>(w.tracking);
                 CopyKeyframeInfoNumbers(w, k);
                 k.pose = FromWire(w.pose);
               });
  FromWireEach(in.places, out.places, [](const placegraph_msg_PlaceInfo& w, core::PlaceInfo& p) {
    p.category = Text(w.category);
    CopyPlaceInfoNumbers(w, p);
    Copy(w.neighbours, p.neighbours);
    FromWireEach(w.objects, p.objects, CopyClassCount<placegraph_msg_ClassCount, core::ObjectCount>);
    FromWireEach(w.robots, p.robots,
                 [](const placegraph_msg_RobotId& id, std::string& r) { r = Text(id); });
  });
}

void ToWire(const core::LocalizeRequest& in, placegraph_msg_LocalizeRequest& out,
            WireBuffers& buffers) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.first_node_detected = in.first_node_detected;
  out.first_junction = ToEnum<placegraph_msg_JunctionType>(in.first_junction);
  out.max_hypotheses = in.max_hypotheses;
  ToWireEach(in.steps, out.steps, buffers,
             [&buffers](const core::ObservedStep& s, placegraph_msg_ObservedStep& w) {
               w.junction = ToEnum<placegraph_msg_JunctionType>(s.junction);
               w.turn_rad = s.turn_rad;
               w.travelled_m = s.travelled_m;
               ToWireEach(s.objects, w.objects, buffers,
                          CopyObservedObject<core::ObservedObject, placegraph_msg_ObservedObject>);
             });
}

void FromWire(const placegraph_msg_LocalizeRequest& in, core::LocalizeRequest& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  out.first_node_detected = in.first_node_detected;
  out.first_junction = Enum<core::JunctionType>(in.first_junction);
  out.max_hypotheses = in.max_hypotheses;
  FromWireEach(in.steps, out.steps, [](const placegraph_msg_ObservedStep& w, core::ObservedStep& s) {
    s.junction = Enum<core::JunctionType>(w.junction);
    s.turn_rad = w.turn_rad;
    s.travelled_m = w.travelled_m;
    FromWireEach(w.objects, s.objects,
                 CopyObservedObject<placegraph_msg_ObservedObject, core::ObservedObject>);
  });
}

void ToWire(const core::LocalizeReply& in, placegraph_msg_LocalizeReply& out,
            WireBuffers& buffers) {
  out.error = ToEnum<placegraph_msg_LocalizeError>(in.error);
  ToWireEach(in.hypotheses, out.hypotheses, buffers,
             [](const core::PathHypothesis& h, placegraph_msg_PathHypothesis& w) {
               Lend(h.junction_ids, w.junction_ids);
               CopyPathPosition(h, w);
             });
}

void FromWire(const placegraph_msg_LocalizeReply& in, core::LocalizeReply& out) {
  out.error = Enum<core::LocalizeError>(in.error);
  FromWireEach(in.hypotheses, out.hypotheses,
               [](const placegraph_msg_PathHypothesis& w, core::PathHypothesis& h) {
                 Copy(w.junction_ids, h.junction_ids);
                 CopyPathPosition(w, h);
               });
}

void ToWire(const core::RouteRequest& in, placegraph_msg_RouteRequest& out, WireBuffers& buffers) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.from_kind = ToEnum<placegraph_msg_NodeKind>(in.from_kind);
  out.to_kind = ToEnum<placegraph_msg_NodeKind>(in.to_kind);
  out.from_by = ToEnum<placegraph_msg_RouteEndKind>(in.from_by);
  out.to_by = ToEnum<placegraph_msg_RouteEndKind>(in.to_by);
  out.cost = ToEnum<placegraph_msg_RouteCost>(in.cost);
  CopyString(in.to_category, out.to_category);
  ToWireEach(in.avoid_nodes, out.avoid_nodes, buffers,
             [](const core::RouteNodeRef& n, placegraph_msg_RouteNodeRef& w) {
               w.kind = ToEnum<placegraph_msg_NodeKind>(n.kind);
               w.id = n.id;
             });
  Lend(in.avoid_edges, out.avoid_edges);
  CopyRouteRequestNumbers(in, out);
}

void FromWire(const placegraph_msg_RouteRequest& in, core::RouteRequest& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  out.from_kind = Enum<core::NodeKind>(in.from_kind);
  out.to_kind = Enum<core::NodeKind>(in.to_kind);
  out.from_by = Enum<core::RouteEndKind>(in.from_by);
  out.to_by = Enum<core::RouteEndKind>(in.to_by);
  out.cost = Enum<core::RouteCost>(in.cost);
  out.to_category = Text(in.to_category);
  FromWireEach(in.avoid_nodes, out.avoid_nodes, [](const placegraph_msg_RouteNodeRef& w, core::RouteNodeRef& n) {
    n.kind = Enum<core::NodeKind>(w.kind);
    n.id = w.id;
  });
  Copy(in.avoid_edges, out.avoid_edges);
  CopyRouteRequestNumbers(in, out);
}

void ToWire(const core::RouteReply& in, placegraph_msg_RouteReply& out, WireBuffers& buffers) {
  out.length_m = in.length_m;
  out.error = ToEnum<placegraph_msg_RouteError>(in.error);
  out.cost = in.cost;
  ToWireEach(in.steps, out.steps, buffers, [](const core::RouteStep& s, placegraph_msg_RouteStep& w) {
    w.kind = ToEnum<placegraph_msg_NodeKind>(s.kind);
    CopyString(s.instruction, w.instruction);
    CopyRouteStepNumbers(s, w);
  });
}

void FromWire(const placegraph_msg_RouteReply& in, core::RouteReply& out) {
  out.length_m = in.length_m;
  out.error = Enum<core::RouteError>(in.error);
  out.cost = in.cost;
  FromWireEach(in.steps, out.steps, [](const placegraph_msg_RouteStep& w, core::RouteStep& s) {
    s.kind = Enum<core::NodeKind>(w.kind);
    s.instruction = Text(w.instruction);
    CopyRouteStepNumbers(w, s);
  });
}

void ToWire(const core::ConfigReply& in, placegraph_msg_ConfigReply& out, WireBuffers& buffers) {
  ToWireEach(in.entries, out.entries, buffers,
             [](const core::ConfigEntry& e, placegraph_msg_ConfigEntry& w) {
               CopyString(e.key, w.key);
               CopyString(e.value, w.value);
               CopyString(e.comment, w.comment);
             });
}

void FromWire(const placegraph_msg_ConfigReply& in, core::ConfigReply& out) {
  FromWireEach(in.entries, out.entries,
               [](const placegraph_msg_ConfigEntry& w, core::ConfigEntry& e) {
                 e = {Text(w.key), Text(w.value), Text(w.comment)};
               });
}

void ToWire(const core::JunctionsRequest& in, placegraph_msg_JunctionsRequest& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
}

void FromWire(const placegraph_msg_JunctionsRequest& in, core::JunctionsRequest& out) { out.map_id = Text(in.map_id); }

void ToWire(const core::JunctionsReply& in, placegraph_msg_JunctionsReply& out, WireBuffers& buffers) {
  ToWireEach(in.junctions, out.junctions, buffers, [](const core::JunctionInfo& j, placegraph_msg_JunctionInfo& w) {
    w.type = ToEnum<placegraph_msg_JunctionType>(j.type);
    w.origin = ToEnum<placegraph_msg_JunctionOrigin>(j.origin);
    CopyJunctionNumbers(j, w);
  });
  ToWireEach(in.edges, out.edges, buffers, CopyCorridorEdge<core::CorridorEdgeInfo, placegraph_msg_CorridorEdgeInfo>);
  out.junction_count = in.junction_count;
  out.edge_count = in.edge_count;
}

void FromWire(const placegraph_msg_JunctionsReply& in, core::JunctionsReply& out) {
  FromWireEach(in.junctions, out.junctions, [](const placegraph_msg_JunctionInfo& w, core::JunctionInfo& j) {
    j.type = Enum<core::JunctionType>(w.type);
    j.origin = Enum<core::JunctionOrigin>(w.origin);
    CopyJunctionNumbers(w, j);
  });
  FromWireEach(in.edges, out.edges, CopyCorridorEdge<placegraph_msg_CorridorEdgeInfo, core::CorridorEdgeInfo>);
  out.junction_count = in.junction_count;
  out.edge_count = in.edge_count;
}

void ToWire(const Correlation& correlation, placegraph_msg_RequestHeader& out) {
  CopyString(correlation.client_id, out.client_id);
  out.sequence_number = correlation.sequence_number;
}

void ToWire(const Status& status, const Correlation& correlation,
            placegraph_msg_ReplyHeader& out) {
  // The id came from a request header, so it fits string<64> already.
  CopyString(correlation.client_id, out.client_id);
  out.sequence_number = correlation.sequence_number;
  // The core and wire error codes are the same list (status.h says so).
  out.error = static_cast<placegraph_msg_ErrorCode>(status.code());
  CopyString(ReplyMessageOf(status), out.message);
}

Correlation CorrelationOf(const placegraph_msg_RequestHeader& header) {
  return {Text(header.client_id), header.sequence_number};
}

Correlation CorrelationOf(const placegraph_msg_ReplyHeader& header) {
  return {Text(header.client_id), header.sequence_number};
}

Status StatusFromWire(const placegraph_msg_ReplyHeader& in) {
  return ReplyStatusOf(static_cast<uint32_t>(in.error), Text(in.message));
}


}  // namespace placegraph::transport::cyclonedds
