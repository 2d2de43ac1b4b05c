#include "service/transport/cyclonedds/conversions.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "service/transport/wire_bounds.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Copies `value` into a string<N - 1> (the C array holds the NUL). DdsTransport checked the
// bound; a longer value is cut rather than allowed to overrun the array.
template <size_t N>
void CopyString(const std::string& value, char (&out)[N]) {
  const size_t size = std::min(value.size(), N - 1);
  std::memcpy(out, value.data(), size);
  out[size] = '\0';
}

// A received string; a peer's unterminated array is read up to its end, never beyond.
template <size_t N>
std::string Text(const char (&in)[N]) {
  return std::string(in, strnlen(in, N));
}

template <typename CoreEnum, typename WireEnum>
CoreEnum Enum(WireEnum value) {
  return EnumFromWire<CoreEnum>(static_cast<uint32_t>(value));
}

template <typename WireEnum, typename CoreEnum>
WireEnum ToEnum(CoreEnum value) {
  return static_cast<WireEnum>(value);
}

// Points `out` at `in`'s elements without copying: the wire sample borrows from `in`, which must
// outlive the write. Cyclone serializes during dds_write and never frees a non-released buffer.
template <typename Seq, typename T>
void Lend(const std::vector<T>& in, Seq& out) {
  static_assert(std::is_same_v<std::remove_pointer_t<decltype(out._buffer)>, T>,
                "element types must match to lend a buffer");
  out._buffer = const_cast<T*>(in.data());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
}

template <typename Seq, typename T>
void Copy(const Seq& in, std::vector<T>& out) {
  out.assign(in._buffer, in._buffer + in._length);
}

// Copies each element into an array owned by `buffers` with `copy(const In&, Out&)`.
template <typename In, typename Seq, typename CopyElement>
void ToWireEach(const std::vector<In>& in, Seq& out, WireBuffers& buffers, CopyElement copy) {
  using Out = std::remove_pointer_t<decltype(out._buffer)>;
  out._buffer = buffers.Allocate<Out>(in.size());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
  for (size_t i = 0; i < in.size(); ++i) copy(in[i], out._buffer[i]);
}

template <typename Seq, typename Out, typename CopyElement>
void FromWireEach(const Seq& in, std::vector<Out>& out, CopyElement copy) {
  out.clear();
  out.resize(in._length);
  for (size_t i = 0; i < in._length; ++i) copy(in._buffer[i], out[i]);
}

void ToWire(const core::Pose& in, placegraph_msg_Pose3D& out) {
  out = {in.translation.x(), in.translation.y(), in.translation.z(), in.rotation.w(),
         in.rotation.x(),    in.rotation.y(),    in.rotation.z()};
}

core::Pose FromWire(const placegraph_msg_Pose3D& in) {
  core::Pose pose;
  pose.translation = Eigen::Vector3d(in.x, in.y, in.z);
  pose.rotation = Eigen::Quaterniond(in.qw, in.qx, in.qy, in.qz);
  return pose;
}

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
void CopyDetection(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.confidence = in.confidence;
  out.bbox_cx = in.bbox_cx;
  out.bbox_cy = in.bbox_cy;
  out.bbox_w = in.bbox_w;
  out.bbox_h = in.bbox_h;
  out.bearing_rad = in.bearing_rad;
}

template <typename In, typename Out>
void CopyScanNumbers(const In& in, Out& out) {
  out.scan_id = in.scan_id;
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.angle_min_rad = in.angle_min_rad;
  out.angle_increment_rad = in.angle_increment_rad;
  out.range_max_m = in.range_max_m;
}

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
}

template <typename In, typename Out>
void CopyRouteRequestNumbers(const In& in, Out& out) {
  out.from_id = in.from_id;
  out.to_id = in.to_id;
  out.to_class = in.to_class;
  out.avoid_blocked = in.avoid_blocked;
}

}  // namespace

void ToWire(const core::Keyframe& in, placegraph_msg_Keyframe& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  ToWire(in.pose, out.pose);
  out.tracking = ToEnum<placegraph_msg_TrackingState>(in.tracking);
  Lend(in.landmark_ids, out.landmark_ids);
  Lend(in.descriptors, out.descriptors);
}

void FromWire(const placegraph_msg_Keyframe& in, core::Keyframe& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.pose = FromWire(in.pose);
  out.tracking = Enum<core::TrackingState>(in.tracking);
  Copy(in.landmark_ids, out.landmark_ids);
  Copy(in.descriptors, out.descriptors);
}

void ToWire(const core::DetectionSet& in, placegraph_msg_DetectionSet& out, WireBuffers& buffers) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  ToWireEach(in.detections, out.detections, buffers,
             CopyDetection<core::Detection, placegraph_msg_Detection>);
}

void FromWire(const placegraph_msg_DetectionSet& in, core::DetectionSet& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  FromWireEach(in.detections, out.detections,
               CopyDetection<placegraph_msg_Detection, core::Detection>);
}

void ToWire(const core::Scan& in, placegraph_msg_Scan& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  CopyScanNumbers(in, out);
  ToWire(in.pose, out.pose);
  Lend(in.ranges_m, out.ranges_m);
  Lend(in.qualities, out.qualities);
}

void FromWire(const placegraph_msg_Scan& in, core::Scan& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  CopyScanNumbers(in, out);
  out.pose = FromWire(in.pose);
  Copy(in.ranges_m, out.ranges_m);
  Copy(in.qualities, out.qualities);
}

void ToWire(const core::LoopClosure& in, placegraph_msg_LoopClosure& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  CopyString(in.matched_robot_id, out.matched_robot_id);
  out.keyframe_id = in.keyframe_id;
  out.matched_keyframe_id = in.matched_keyframe_id;
  ToWire(in.relative_pose, out.relative_pose);
  out.score = in.score;
}

void FromWire(const placegraph_msg_LoopClosure& in, core::LoopClosure& out) {
  out = {Text(in.map_id),          Text(in.robot_id),      in.keyframe_id,
         Text(in.matched_robot_id), in.matched_keyframe_id, FromWire(in.relative_pose),
         in.score};
}

void ToWire(const core::Ack& in, placegraph_msg_Ack& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.last_keyframe_id = in.last_keyframe_id;
  out.keyframes_stored = in.keyframes_stored;
}

void FromWire(const placegraph_msg_Ack& in, core::Ack& out) {
  out = {Text(in.map_id), Text(in.robot_id), in.last_keyframe_id, in.keyframes_stored};
}

void ToWire(const core::Reject& in, placegraph_msg_Reject& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.kind = ToEnum<placegraph_msg_SampleKind>(in.kind);
  out.sample_id = in.sample_id;
  out.reason = ToEnum<placegraph_msg_RejectReason>(in.reason);
  CopyString(in.message, out.message);
}

void FromWire(const placegraph_msg_Reject& in, core::Reject& out) {
  out = {Text(in.map_id), Text(in.robot_id), Enum<core::SampleKind>(in.kind), in.sample_id,
         Enum<core::RejectReason>(in.reason), Text(in.message)};
}

void ToWire(const core::MapEvent& in, placegraph_msg_MapEvent& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  out.sequence_number = in.sequence_number;
  out.entity = ToEnum<placegraph_msg_EntityKind>(in.entity);
  out.entity_id = in.entity_id;
  out.kind = ToEnum<placegraph_msg_EventKind>(in.kind);
  out.merged_into_id = in.merged_into_id;
  CopyString(in.detail, out.detail);
}

void FromWire(const placegraph_msg_MapEvent& in, core::MapEvent& out) {
  out = {Text(in.map_id), in.sequence_number, Enum<core::EntityKind>(in.entity), in.entity_id,
         Enum<core::EventKind>(in.kind), in.merged_into_id, Text(in.detail)};
}

void ToWire(const core::MapQueryRequest& in, placegraph_msg_MapQueryRequest& out, WireBuffers&) {
  out.kind = ToEnum<placegraph_msg_MapQueryKind>(in.kind);
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.entity_id = in.entity_id;
  out.limit = in.limit;
}

void FromWire(const placegraph_msg_MapQueryRequest& in, core::MapQueryRequest& out) {
  out = {Enum<core::MapQueryKind>(in.kind), Text(in.map_id), Text(in.robot_id), in.entity_id,
         in.limit};
}

void ToWire(const core::MapQueryReply& in, placegraph_msg_MapQueryReply& out,
            WireBuffers& buffers) {
  CopyReplyTotals(in, out);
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
  ToWireEach(in.hypotheses, out.hypotheses, buffers,
             [](const core::PathHypothesis& h, placegraph_msg_PathHypothesis& w) {
               Lend(h.junction_ids, w.junction_ids);
               w.weight = h.weight;
             });
}

void FromWire(const placegraph_msg_LocalizeReply& in, core::LocalizeReply& out) {
  FromWireEach(in.hypotheses, out.hypotheses,
               [](const placegraph_msg_PathHypothesis& w, core::PathHypothesis& h) {
                 Copy(w.junction_ids, h.junction_ids);
                 h.weight = w.weight;
               });
}

void ToWire(const core::RouteRequest& in, placegraph_msg_RouteRequest& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.from_kind = ToEnum<placegraph_msg_NodeKind>(in.from_kind);
  out.to_kind = ToEnum<placegraph_msg_NodeKind>(in.to_kind);
  CopyRouteRequestNumbers(in, out);
}

void FromWire(const placegraph_msg_RouteRequest& in, core::RouteRequest& out) {
  out.map_id = Text(in.map_id);
  out.robot_id = Text(in.robot_id);
  out.from_kind = Enum<core::NodeKind>(in.from_kind);
  out.to_kind = Enum<core::NodeKind>(in.to_kind);
  CopyRouteRequestNumbers(in, out);
}

void ToWire(const core::RouteReply& in, placegraph_msg_RouteReply& out, WireBuffers& buffers) {
  out.length_m = in.length_m;
  ToWireEach(in.steps, out.steps, buffers, [](const core::RouteStep& s, placegraph_msg_RouteStep& w) {
    w.kind = ToEnum<placegraph_msg_NodeKind>(s.kind);
    CopyString(s.instruction, w.instruction);
    CopyRouteStepNumbers(s, w);
  });
}

void FromWire(const placegraph_msg_RouteReply& in, core::RouteReply& out) {
  out.length_m = in.length_m;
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
