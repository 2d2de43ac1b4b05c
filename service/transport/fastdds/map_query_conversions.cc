// map_query request and reply (see conversions.h); the reply is the largest type on the wire.
#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
namespace {

// The bounds of idl/placegraph.idl (wire_bounds.h).
using namespace idl;

Status RobotStatusToWire(const core::RobotStatus& in, msg::RobotStatus& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("RobotStatus.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("RobotStatus.robot_id", in.robot_id, out.robot_id()));
  out.keyframes_stored(in.keyframes_stored);
  out.last_keyframe_id(in.last_keyframe_id);
  out.rejects(in.rejects);
  out.ingest_rate_hz(in.ingest_rate_hz);
  out.last_seen_ns(in.last_seen_ns);
  return Status::Ok();
}

Status RobotStatusFromWire(const msg::RobotStatus& in, core::RobotStatus& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.keyframes_stored = in.keyframes_stored();
  out.last_keyframe_id = in.last_keyframe_id();
  out.rejects = in.rejects();
  out.ingest_rate_hz = in.ingest_rate_hz();
  out.last_seen_ns = in.last_seen_ns();
  return Status::Ok();
}

Status RejectCountToWire(const core::RejectCount& in, msg::RejectCount& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("RejectCount.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RejectCount.reason", in.reason, core::kRejectReasonCount, out.reason()));
  out.count(in.count);
  return Status::Ok();
}

Status RejectCountFromWire(const msg::RejectCount& in, core::RejectCount& out) {
  out.robot_id = FromFixed(in.robot_id());
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RejectCount.reason", in.reason(), core::kRejectReasonCount, out.reason));
  out.count = in.count();
  return Status::Ok();
}

Status MapInfoToWire(const core::MapInfo& in, msg::MapInfo& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("MapInfo.map_id", in.map_id, out.map_id()));
  out.created_ns(in.created_ns);
  out.keyframes(in.keyframes);
  out.robots(in.robots);
  out.places(in.places);
  out.junctions(in.junctions);
  out.edges(in.edges);
  return Status::Ok();
}

Status MapInfoFromWire(const msg::MapInfo& in, core::MapInfo& out) {
  out.map_id = FromFixed(in.map_id());
  out.created_ns = in.created_ns();
  out.keyframes = in.keyframes();
  out.robots = in.robots();
  out.places = in.places();
  out.junctions = in.junctions();
  out.edges = in.edges();
  return Status::Ok();
}

Status KeyframeInfoToWire(const core::KeyframeInfo& in, msg::KeyframeInfo& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("KeyframeInfo.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("KeyframeInfo.tracking", in.tracking, kTrackingStateCount, out.tracking()));
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  PoseToWire(in.pose, out.pose());
  out.place_id(in.place_id);
  out.landmarks(in.landmarks);
  out.detections(in.detections);
  return Status::Ok();
}

Status KeyframeInfoFromWire(const msg::KeyframeInfo& in, core::KeyframeInfo& out) {
  out.robot_id = FromFixed(in.robot_id());
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("KeyframeInfo.tracking", in.tracking(), kTrackingStateCount, out.tracking));
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = PoseFromWire(in.pose());
  out.place_id = in.place_id();
  out.landmarks = in.landmarks();
  out.detections = in.detections();
  return Status::Ok();
}

Status PlaceInfoToWire(const core::PlaceInfo& in, msg::PlaceInfo& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("PlaceInfo.category", in.category, out.category()));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("PlaceInfo.objects", in.objects.size(), kMaxPlaceObjects));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("PlaceInfo.neighbours", in.neighbours.size(), kMaxPlaceNeighbours));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("PlaceInfo.robots", in.robots.size(), kMaxPlaceRobots));
  out.place_id(in.place_id);
  out.keyframes(in.keyframes);
  out.centroid_x(in.centroid_x);
  out.centroid_y(in.centroid_y);
  out.min_x(in.min_x);
  out.min_y(in.min_y);
  out.max_x(in.max_x);
  out.max_y(in.max_y);
  out.merged_into_id(in.merged_into_id);
  out.objects().clear();
  for (const core::ObjectCount& in_object : in.objects) {
    msg::ClassCount object;
    object.class_id(in_object.class_id);
    object.count(in_object.count);
    object.sightings(in_object.sightings);
    out.objects().push_back(object);
  }
  out.neighbours(in.neighbours);
  out.neighbour_count(in.neighbour_count);
  out.robot_count(in.robot_count);
  return ConvertSequence("PlaceInfo.robots", in.robots, out.robots(),
                         [](const std::string& robot, msg::RobotId& wire) {
                           return CopyString("robot id", robot, wire);
                         });
}

Status PlaceInfoFromWire(const msg::PlaceInfo& in, core::PlaceInfo& out) {
  out.place_id = in.place_id();
  out.category = FromFixed(in.category());
  out.keyframes = in.keyframes();
  out.centroid_x = in.centroid_x();
  out.centroid_y = in.centroid_y();
  out.min_x = in.min_x();
  out.min_y = in.min_y();
  out.max_x = in.max_x();
  out.max_y = in.max_y();
  out.merged_into_id = in.merged_into_id();
  out.objects.clear();
  for (const msg::ClassCount& object : in.objects()) {
    out.objects.push_back({object.class_id(), object.count(), object.sightings()});
  }
  out.neighbours = in.neighbours();
  out.robots.clear();
  for (const msg::RobotId& robot : in.robots()) out.robots.push_back(FromFixed(robot));
  out.neighbour_count = in.neighbour_count();
  out.robot_count = in.robot_count();
  return Status::Ok();
}

}  // namespace

Status ToWire(const core::MapQueryRequest& in, const Correlation& correlation,
              msg::MapQueryRequest& out) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header()));
  PLACEGRAPH_WIRE_CHECK(EnumToWire("MapQueryRequest.kind", in.kind, kMapQueryKindCount, out.kind()));
  PLACEGRAPH_WIRE_CHECK(CopyString("MapQueryRequest.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("MapQueryRequest.robot_id", in.robot_id, out.robot_id()));
  out.entity_id(in.entity_id);
  out.limit(in.limit);
  return Status::Ok();
}

Status FromWire(const msg::MapQueryRequest& in, core::MapQueryRequest& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("MapQueryRequest.kind", in.kind(), kMapQueryKindCount, out.kind));
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.entity_id = in.entity_id();
  out.limit = in.limit();
  return Status::Ok();
}

Status ToWire(const core::MapQueryReply& in, const Correlation& correlation,
              msg::MapQueryReply& out) {
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.robots", in.robots.size(), kMaxRobots));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("MapQueryReply.reject_counts", in.reject_counts.size(), kMaxRejectCounts));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.maps", in.maps.size(), kMaxMaps));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.keyframes", in.keyframes.size(), kMaxKeyframes));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("MapQueryReply.places", in.places.size(), kMaxPlaces));
  ToWire(in.status, correlation, out.header());
  out.service_time_ns(in.service_time_ns);
  out.uptime_s(in.uptime_s);
  out.keyframes_total(in.keyframes_total);
  out.rejects_total(in.rejects_total);
  out.robot_count(in.robot_count);
  out.reject_pair_count(in.reject_pair_count);
  PLACEGRAPH_WIRE_CHECK(
      ConvertSequence("MapQueryReply.robots", in.robots, out.robots(), RobotStatusToWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.reject_counts", in.reject_counts,
                                      out.reject_counts(), RejectCountToWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.maps", in.maps, out.maps(), MapInfoToWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.keyframes", in.keyframes, out.keyframes(),
                                      KeyframeInfoToWire));
  return ConvertSequence("MapQueryReply.places", in.places, out.places(), PlaceInfoToWire);
}

Status FromWire(const msg::MapQueryReply& in, core::MapQueryReply& out) {
  out.status = StatusFromWire(in.header());
  out.service_time_ns = in.service_time_ns();
  out.uptime_s = in.uptime_s();
  out.keyframes_total = in.keyframes_total();
  out.rejects_total = in.rejects_total();
  out.robot_count = in.robot_count();
  out.reject_pair_count = in.reject_pair_count();
  PLACEGRAPH_WIRE_CHECK(
      ConvertSequence("MapQueryReply.robots", in.robots(), out.robots, RobotStatusFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.reject_counts", in.reject_counts(),
                                      out.reject_counts, RejectCountFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.maps", in.maps(), out.maps, MapInfoFromWire));
  PLACEGRAPH_WIRE_CHECK(ConvertSequence("MapQueryReply.keyframes", in.keyframes(), out.keyframes,
                                      KeyframeInfoFromWire));
  return ConvertSequence("MapQueryReply.places", in.places(), out.places, PlaceInfoFromWire);
}

}  // namespace placegraph::transport::fastdds
