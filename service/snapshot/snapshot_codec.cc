#include "service/snapshot/snapshot_codec.h"

#include <algorithm>
#include <limits>

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include "service/snapshot/snapshot.pb.h"
#include "service/snapshot/snapshot_check.h"

namespace placegraph::snapshot {
namespace {

namespace pb = placegraph::snapshot::proto;

void ToProto(const core::PlaceInfo& in, pb::Place& out) {
  out.set_place_id(in.place_id);
  out.set_merged_into(in.merged_into_id);
  out.set_category(in.category);
  out.set_keyframes(in.keyframes);
  out.set_centroid_x(in.centroid_x);
  out.set_centroid_y(in.centroid_y);
  out.set_min_x(in.min_x);
  out.set_min_y(in.min_y);
  out.set_max_x(in.max_x);
  out.set_max_y(in.max_y);
  for (const core::ObjectCount& o : in.objects) {
    pb::ObjectCount& w = *out.add_objects();
    w.set_class_id(o.class_id);
    w.set_count(o.count);
    w.set_sightings(o.sightings);
  }
  for (const std::string& r : in.robots) out.add_robots(r);
}

core::PlaceInfo FromProto(const pb::Place& in) {
  core::PlaceInfo out;
  out.place_id = in.place_id();
  out.merged_into_id = in.merged_into();
  out.category = in.category();
  out.keyframes = in.keyframes();
  out.centroid_x = in.centroid_x();
  out.centroid_y = in.centroid_y();
  out.min_x = in.min_x();
  out.min_y = in.min_y();
  out.max_x = in.max_x();
  out.max_y = in.max_y();
  for (const pb::ObjectCount& o : in.objects()) {
    out.objects.push_back({static_cast<uint16_t>(o.class_id()), o.count(), o.sightings()});
  }
  out.robots.assign(in.robots().begin(), in.robots().end());
  return out;
}

void ToProto(const core::PlaceEdge& in, pb::PlaceEdge& out) {
  out.set_edge_id(in.id);
  out.set_from_id(in.from);
  out.set_to_id(in.to);
  out.set_kind(static_cast<pb::EdgeKind>(in.kind));
  out.set_length_m(in.length_m);
  out.set_traversals(in.traversals);
  out.set_blocked(in.blocked);
}

core::PlaceEdge FromProto(const pb::PlaceEdge& in) {
  return {in.edge_id(), in.from_id(), in.to_id(), static_cast<core::EdgeKind>(in.kind()),
          in.length_m(), in.traversals(), in.blocked()};
}

void ToProto(const core::KeyframeInfo& in, pb::Keyframe& out) {
  out.set_robot_id(in.robot_id);
  out.set_keyframe_id(in.keyframe_id);
  out.set_stamp_ns(in.stamp_ns);
  out.set_x(in.pose.translation.x());
  out.set_y(in.pose.translation.y());
  out.set_z(in.pose.translation.z());
  out.set_qw(in.pose.rotation.w());
  out.set_qx(in.pose.rotation.x());
  out.set_qy(in.pose.rotation.y());
  out.set_qz(in.pose.rotation.z());
  out.set_tracking(static_cast<uint32_t>(in.tracking));
  out.set_place_id(in.place_id);
}

core::KeyframeInfo FromProto(const pb::Keyframe& in) {
  core::KeyframeInfo out;
  out.robot_id = in.robot_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose.translation = {in.x(), in.y(), in.z()};
  out.pose.rotation = Eigen::Quaterniond(in.qw(), in.qx(), in.qy(), in.qz());
  out.tracking = static_cast<core::TrackingState>(in.tracking());
  out.place_id = in.place_id();
  return out;
}

void ToProto(const core::JunctionInfo& in, pb::Junction& out) {
  out.set_junction_id(in.junction_id);
  out.set_type(static_cast<pb::JunctionType>(in.type));
  out.set_x(in.x);
  out.set_y(in.y);
  out.set_observations(in.observations);
  out.set_place_id(in.place_id);
}

core::JunctionInfo FromProto(const pb::Junction& in) {
  return {in.junction_id(), static_cast<core::JunctionType>(in.type()), in.x(), in.y(),
          in.observations(), in.place_id()};
}

void ToProto(const core::CorridorEdgeInfo& in, pb::CorridorEdge& out) {
  out.set_edge_id(in.edge_id);
  out.set_from_id(in.from_id);
  out.set_to_id(in.to_id);
  out.set_length_m(in.length_m);
  out.set_heading_change_rad(in.heading_change_rad);
  out.set_traversals(in.traversals);
}

core::CorridorEdgeInfo FromProto(const pb::CorridorEdge& in) {
  return {in.edge_id(), in.from_id(), in.to_id(), in.length_m(), in.heading_change_rad(), in.traversals()};
}

void ToProto(const EdgeObject& in, pb::EdgeObject& out) {
  out.set_edge_id(in.edge_id);
  out.set_object_id(in.object_id);
  out.set_class_id(in.class_id);
  out.set_reference_node(in.reference_node);
  out.set_d_n(in.d_n);
  out.set_d_e(in.d_e);
  out.set_visibility(in.visibility);
  out.set_observations(in.observations);
  out.set_missed_passes(in.missed_passes);
}

EdgeObject FromProto(const pb::EdgeObject& in) {
  return {in.edge_id(), in.object_id(), static_cast<uint16_t>(in.class_id()),
          in.reference_node(), in.d_n(), in.d_e(), static_cast<int8_t>(in.visibility()),
          in.observations(), in.missed_passes()};
}

void ToProto(const EdgeBlock& in, pb::EdgeBlock& out) {
  out.set_edge_id(in.edge_id);
  out.set_reason(in.reason);
  out.set_since_ns(in.since_ns);
}

EdgeBlock FromProto(const pb::EdgeBlock& in) { return {in.edge_id(), in.reason(), in.since_ns()}; }

void ToProto(const EdgeRestriction& in, pb::EdgeRestriction& out) {
  out.set_robot_id(in.robot_id);
  out.set_edge_id(in.edge_id);
  out.set_reason(in.reason);
}

EdgeRestriction FromProto(const pb::EdgeRestriction& in) { return {in.robot_id(), in.edge_id(), in.reason()}; }

void ToProto(const TraversalStatistics& in, pb::TraversalStatistics& out) {
  out.set_edge_id(in.edge_id);
  out.set_count(in.count);
  out.set_mean_s(in.mean_s);
  out.set_stddev_s(in.stddev_s);
  out.set_min_s(in.min_s);
  out.set_max_s(in.max_s);
}

TraversalStatistics FromProto(const pb::TraversalStatistics& in) {
  return {in.edge_id(), in.count(), in.mean_s(), in.stddev_s(), in.min_s(), in.max_s()};
}

template <typename Core, typename Repeated>
void AddAll(const std::vector<Core>& in, Repeated* out) {
  out->Reserve(static_cast<int>(in.size()));
  for (const Core& c : in) ToProto(c, *out->Add());
}

template <typename Core, typename Repeated>
void TakeAll(const Repeated& in, std::vector<Core>& out) {
  out.reserve(in.size());
  for (const auto& w : in) out.push_back(FromProto(w));
}

// What the core types cannot hold: checked on the message, before the narrowing copies.
Status CheckRanges(const pb::MapSnapshot& m) {
  for (const pb::Place& p : m.places()) {
    for (const pb::ObjectCount& o : p.objects()) {
      if (o.class_id() >= core::kObjectClassCount) {
        return InvalidArgument("place " + std::to_string(p.place_id()) + ": object class " +
                               std::to_string(o.class_id()) + " is not a COCO class (0-79)");
      }
    }
  }
  for (const pb::PlaceEdge& e : m.place_edges()) {
    if (e.kind() < pb::EDGE_KIND_WEAK || e.kind() > pb::EDGE_KIND_TRAVERSED) {
      return InvalidArgument("place edge " + std::to_string(e.edge_id()) + ": kind " + std::to_string(e.kind()) +
                             " is not WEAK, STRONG or TRAVERSED");
    }
  }
  for (const pb::Keyframe& k : m.keyframes()) {
    if (k.tracking() >= core::kTrackingStateCount) {
      return InvalidArgument("keyframe " + k.robot_id() + "/" + std::to_string(k.keyframe_id()) + ": tracking " +
                             std::to_string(k.tracking()) + " is not OK, LOST or RELOCALIZED");
    }
  }
  for (const pb::Junction& j : m.junctions()) {
    if (j.type() <= pb::JUNCTION_TYPE_NONE || j.type() > pb::JUNCTION_TYPE_CROSS) {
      return InvalidArgument("junction " + std::to_string(j.junction_id()) + ": type " + std::to_string(j.type()) +
                             " is not END, T, L or CROSS");
    }
  }
  for (const pb::EdgeObject& o : m.edge_objects()) {
    if (o.class_id() >= core::kObjectClassCount || o.visibility() < -1 || o.visibility() > 1) {
      return InvalidArgument("edge object " + std::to_string(o.edge_id()) + "/" + std::to_string(o.object_id()) +
                             ": class id must be 0-79 and visibility -1, 0 or 1");
    }
  }
  return Status::Ok();
}

}  // namespace

std::string EncodeSnapshot(MapSnapshot snapshot) {
  SortSnapshot(snapshot);
  pb::MapSnapshot message;
  message.set_format_version(kSnapshotFormatVersion);
  message.set_map_id(snapshot.map_id);
  AddAll(snapshot.places, message.mutable_places());
  AddAll(snapshot.place_edges, message.mutable_place_edges());
  AddAll(snapshot.keyframes, message.mutable_keyframes());
  AddAll(snapshot.junctions, message.mutable_junctions());
  AddAll(snapshot.corridor_edges, message.mutable_corridor_edges());
  AddAll(snapshot.edge_objects, message.mutable_edge_objects());
  AddAll(snapshot.blocked, message.mutable_blocked());
  AddAll(snapshot.restrictions, message.mutable_restrictions());
  AddAll(snapshot.traversal_statistics, message.mutable_traversal_statistics());
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    message.SerializeToCodedStream(&coded);
  }
  return bytes;
}

Result<MapSnapshot> DecodeSnapshot(std::string_view bytes) {
  if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    return InvalidArgument("snapshot of " + std::to_string(bytes.size()) + " bytes is beyond protobuf's 2 GiB");
  }
  pb::MapSnapshot message;
  if (!message.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return InvalidArgument("not a placegraph map snapshot (protobuf parse failed)");
  }
  if (message.format_version() != kSnapshotFormatVersion) {
    return InvalidArgument("snapshot format version " + std::to_string(message.format_version()) +
                           " is not the one this build reads (" + std::to_string(kSnapshotFormatVersion) + ")");
  }
  if (Status s = CheckRanges(message); !s.ok()) return s;
  MapSnapshot s;
  s.map_id = message.map_id();
  TakeAll(message.places(), s.places);
  TakeAll(message.place_edges(), s.place_edges);
  TakeAll(message.keyframes(), s.keyframes);
  TakeAll(message.junctions(), s.junctions);
  TakeAll(message.corridor_edges(), s.corridor_edges);
  TakeAll(message.edge_objects(), s.edge_objects);
  TakeAll(message.blocked(), s.blocked);
  TakeAll(message.restrictions(), s.restrictions);
  TakeAll(message.traversal_statistics(), s.traversal_statistics);
  if (Status s2 = CheckSnapshot(s); !s2.ok()) return s2;
  return s;
}

}  // namespace placegraph::snapshot
