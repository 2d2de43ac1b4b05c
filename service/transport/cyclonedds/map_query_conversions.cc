// map_query request and reply (see conversions.h); the reply is the largest type on the wire.
#include "service/transport/cyclonedds/conversions.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
void CopyRobotStatusNumbers(const In& in, Out& out) {
  out.keyframes_stored = in.keyframes_stored;
  out.last_keyframe_id = in.last_keyframe_id;
  out.rejects = in.rejects;
  out.ingest_rate_hz = in.ingest_rate_hz;
  out.last_seen_ns = in.last_seen_ns;
}

Status RobotStatusToWire(const core::RobotStatus& in, placegraph_msg_RobotStatus& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("RobotStatus.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("RobotStatus.robot_id", in.robot_id, out.robot_id));
  CopyRobotStatusNumbers(in, out);
  return Status::Ok();
}

Status RobotStatusFromWire(const placegraph_msg_RobotStatus& in, core::RobotStatus& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  CopyRobotStatusNumbers(in, out);
  return Status::Ok();
}

Status RejectCountToWire(const core::RejectCount& in, placegraph_msg_RejectCount& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("RejectCount.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RejectCount.reason", in.reason, core::kRejectReasonCount, out.reason));
  out.count = in.count;
  return Status::Ok();
}

Status RejectCountFromWire(const placegraph_msg_RejectCount& in, core::RejectCount& out) {
  out.robot_id = FromFixed(in.robot_id);
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RejectCount.reason", in.reason, core::kRejectReasonCount, out.reason));
  out.count = in.count;
  return Status::Ok();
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

Status MapInfoToWire(const core::MapInfo& in, placegraph_msg_MapInfo& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("MapInfo.map_id", in.map_id, out.map_id));
  CopyMapInfoNumbers(in, out);
  return Status::Ok();
}

Status MapInfoFromWire(const placegraph_msg_MapInfo& in, core::MapInfo& out) {
  out.map_id = FromFixed(in.map_id);
  CopyMapInfoNumbers(in, out);
  return Status::Ok();
}

template <typename In, typename Out>
void CopyKeyframeInfoNumbers(const In& in, Out& out) {
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.place_id = in.place_id;
  out.landmarks = in.landmarks;
  out.detections = in.detections;
}

Status KeyframeInfoToWire(const core::KeyframeInfo& in, placegraph_msg_KeyframeInfo& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("KeyframeInfo.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("KeyframeInfo.tracking", in.tracking, idl::kTrackingStateCount, out.tracking));
  CopyKeyframeInfoNumbers(in, out);
  PoseToWire(in.pose, out.pose);
  return Status::Ok();
}

Status KeyframeInfoFromWire(const placegraph_msg_KeyframeInfo& in, core::KeyframeInfo& out) {
  out.robot_id = FromFixed(in.robot_id);
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("KeyframeInfo.tracking", in.tracking, idl::kTrackingStateCount, out.tracking));
  CopyKeyframeInfoNumbers(in, out);
  out.pose = PoseFromWire(in.pose);
  return Status::Ok();
}

Status ClassCountToWire(const core::ObjectCount& in, placegraph_msg_ClassCount& out) {
  out.class_id = in.class_id;
  out.count = in.count;
  out.sightings = in.sightings;
  return Status::Ok();
}

Status ClassCountFromWire(const placegraph_msg_ClassCount& in, core::ObjectCount& out) {
  out = {in.class_id, in.count, in.sightings};
  return Status::Ok();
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

Status PlaceInfoToWire(const core::PlaceInfo& in, placegraph_msg_PlaceInfo& out,
                       WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(CopyString("PlaceInfo.category", in.category, out.category));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("PlaceInfo.objects", in.objects.size(), idl::kMaxPlaceObjects));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("PlaceInfo.neighbours", in.neighbours.size(), idl::kMaxPlaceNeighbours));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("PlaceInfo.robots", in.robots.size(), idl::kMaxPlaceRobots));
  CopyPlaceInfoNumbers(in, out);
  LendSequence(in.neighbours, out.neighbours);
  PLACEGRAPH_WIRE_CHECK(
      ConvertToWire("PlaceInfo.objects", in.objects, out.objects, buffers, ClassCountToWire));
  // RobotId is a char array: the arena holds the ids as one block of rows.
  char* rows = buffers.Allocate<char>(in.robots.size() * sizeof(placegraph_msg_RobotId));
  out.robots._buffer = reinterpret_cast<placegraph_msg_RobotId*>(rows);
  out.robots._length = out.robots._maximum = static_cast<uint32_t>(in.robots.size());
  out.robots._release = false;
  for (size_t i = 0; i < in.robots.size(); ++i) {
    PLACEGRAPH_WIRE_CHECK(CopyString("PlaceInfo.robots[" + std::to_string(i) + "]", in.robots[i],
                                     out.robots._buffer[i]));
  }
  return Status::Ok();
}

Status PlaceInfoFromWire(const placegraph_msg_PlaceInfo& in, core::PlaceInfo& out) {
  CopyPlaceInfoNumbers(in, out);
  out.category = FromFixed(in.category);
  CopySequence(in.neighbours, out.neighbours);
  out.robots.clear();
  for (uint32_t i = 0; i < in.robots._length; ++i) out.robots.push_back(FromFixed(in.robots._buffer[i]));
  return ConvertFromWire("PlaceInfo.objects", in.objects, out.objects, ClassCountFromWire);
}

}  // namespace

template <typename In, typename Out>
void CopyReplyTotals(const In& in, Out& out) {
  out.service_time_ns = in.service_time_ns;
  out.uptime_s = in.uptime_s;
  out.keyframes_total = in.keyframes_total;
  out.rejects_total = in.rejects_total;
  out.robot_count = in.robot_count;
  out.reject_pair_count = in.reject_pair_count;
}

Status ToWire(const core::MapQueryRequest& in, const Correlation& correlation,
              placegraph_msg_MapQueryRequest& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("MapQueryRequest.kind", in.kind, idl::kMapQueryKindCount, out.kind));
  PLACEGRAPH_WIRE_CHECK(CopyString("MapQueryRequest.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("MapQueryRequest.robot_id", in.robot_id, out.robot_id));
  out.entity_id = in.entity_id;
  out.limit = in.limit;
  return Status::Ok();
}

Status FromWire(const placegraph_msg_MapQueryRequest& in, core::MapQueryRequest& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("MapQueryRequest.kind", in.kind, idl::kMapQueryKindCount, out.kind));
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  out.entity_id = in.entity_id;
  out.limit = in.limit;
  return Status::Ok();
}

Status ToWire(const core::MapQueryReply& in, const Correlation& correlation,
              placegraph_msg_MapQueryReply& out, WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.robots", in.robots.size(), idl::kMaxRobots));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.reject_counts", in.reject_counts.size(),
                                      idl::kMaxRejectCounts));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.maps", in.maps.size(), idl::kMaxMaps));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("MapQueryReply.keyframes", in.keyframes.size(), idl::kMaxKeyframes));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.places", in.places.size(), idl::kMaxPlaces));
  ToWire(in.status, correlation, out.header);
  CopyReplyTotals(in, out);
  PLACEGRAPH_WIRE_CHECK(ConvertToWire("MapQueryReply.robots", in.robots, out.robots, buffers,
                                      RobotStatusToWire));
  PLACEGRAPH_WIRE_CHECK(ConvertToWire("MapQueryReply.reject_counts", in.reject_counts,
                                      out.reject_counts, buffers, RejectCountToWire));
  PLACEGRAPH_WIRE_CHECK(
      ConvertToWire("MapQueryReply.maps", in.maps, out.maps, buffers, MapInfoToWire));
  PLACEGRAPH_WIRE_CHECK(ConvertToWire("MapQueryReply.keyframes", in.keyframes, out.keyframes,
                                      buffers, KeyframeInfoToWire));
  return ConvertToWire("MapQueryReply.places", in.places, out.places, buffers,
                       [&buffers](const core::PlaceInfo& place, placegraph_msg_PlaceInfo& wire) {
                         return PlaceInfoToWire(place, wire, buffers);
                       });
}

Status FromWire(const placegraph_msg_MapQueryReply& in, core::MapQueryReply& out) {
  out.status = StatusFromWire(in.header);
  CopyReplyTotals(in, out);
  PLACEGRAPH_WIRE_CHECK(
      ConvertFromWire("MapQueryReply.robots", in.robots, out.robots, RobotStatusFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertFromWire("MapQueryReply.reject_counts", in.reject_counts,
                                        out.reject_counts, RejectCountFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertFromWire("MapQueryReply.maps", in.maps, out.maps, MapInfoFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertFromWire("MapQueryReply.keyframes", in.keyframes, out.keyframes,
                                        KeyframeInfoFromWire));
  return ConvertFromWire("MapQueryReply.places", in.places, out.places, PlaceInfoFromWire);
}

}  // namespace placegraph::transport::cyclonedds
