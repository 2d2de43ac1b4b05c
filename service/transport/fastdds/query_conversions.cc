// Fast DDS field copies of the query services' requests and replies (map_query, localize, route,
// config, junctions, snapshot, import, import_prior); the topics' are in conversions.cc.
#include "service/transport/fastdds/conversions.h"

#include <string>

#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
using namespace wire;

void ToWire(const core::MapQueryRequest& in, msg::MapQueryRequest& out) {
  out.kind(static_cast<msg::MapQueryKind>(in.kind));
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.entity_id(in.entity_id);
  out.limit(in.limit);
  CopyEach(in.categories, out.categories(), [](const std::string& name, msg::CategoryName& w) { w = name; });
  out.category_prior(in.category_prior);
}

void FromWire(const msg::MapQueryRequest& in, core::MapQueryRequest& out) {
  out = {Enum<core::MapQueryKind>(in.kind()), Text(in.map_id()), Text(in.robot_id()),
         in.entity_id(), in.limit()};
  CopyEach(in.categories(), out.categories, [](const msg::CategoryName& w, std::string& name) { name = Text(w); });
  out.category_prior = in.category_prior();
}

void ToWire(const core::MapQueryReply& in, msg::MapQueryReply& out) {
  out.service_time_ns(in.service_time_ns);
  out.uptime_s(in.uptime_s);
  out.keyframes_total(in.keyframes_total);
  out.rejects_total(in.rejects_total);
  out.robot_count(in.robot_count);
  out.reject_pair_count(in.reject_pair_count);
  out.undecodable_total(in.undecodable_total);
  out.resident_bytes(in.resident_bytes);
  out.pending_samples(in.pending_samples);
  out.pending_bytes(in.pending_bytes);
  out.mapping_queue(in.mapping_queue);
  CopyEach(in.undecodable, out.undecodable(),
           [](const core::UndecodableCount& c, msg::UndecodableCount& w) {
             w.writer() = c.writer;
             w.kind(static_cast<msg::SampleKind>(c.kind));
             w.map_id() = c.map_id;
             w.robot_id() = c.robot_id;
             w.count(c.count);
           });
  CopyEach(in.robots, out.robots(), [](const core::RobotStatus& r, msg::RobotStatus& w) {
    w.map_id() = r.map_id;
    w.robot_id() = r.robot_id;
    w.keyframes_stored(r.keyframes_stored);
    w.last_keyframe_id(r.last_keyframe_id);
    w.rejects(r.rejects);
    w.ingest_rate_hz(r.ingest_rate_hz);
    w.last_seen_ns(r.last_seen_ns);
  });
  CopyEach(in.reject_counts, out.reject_counts(),
           [](const core::RejectCount& c, msg::RejectCount& w) {
             w.robot_id() = c.robot_id;
             w.reason(static_cast<msg::RejectReason>(c.reason));
             w.count(c.count);
           });
  CopyEach(in.maps, out.maps(), [](const core::MapInfo& m, msg::MapInfo& w) {
    w.map_id() = m.map_id;
    w.created_ns(m.created_ns);
    w.keyframes(m.keyframes);
    w.robots(m.robots);
    w.places(m.places);
    w.junctions(m.junctions);
    w.edges(m.edges);
  });
  CopyEach(in.keyframes, out.keyframes(), [](const core::KeyframeInfo& k, msg::KeyframeInfo& w) {
    w.robot_id() = k.robot_id;
    w.keyframe_id(k.keyframe_id);
    w.stamp_ns(k.stamp_ns);
    ToWire(k.pose, w.pose());
    w.tracking(static_cast<msg::TrackingState>(k.tracking));
    w.place_id(k.place_id);
    w.landmarks(k.landmarks);
    w.detections(k.detections);
  });
  CopyEach(in.places, out.places(), [](const core::PlaceInfo& p, msg::PlaceInfo& w) {
    w.place_id(p.place_id);
    w.category() = p.category;
    w.keyframes(p.keyframes);
    w.centroid_x(p.centroid_x);
    w.centroid_y(p.centroid_y);
    w.min_x(p.min_x);
    w.min_y(p.min_y);
    w.max_x(p.max_x);
    w.max_y(p.max_y);
    w.merged_into_id(p.merged_into_id);
    CopyEach(p.objects, w.objects(), [](const core::ObjectCount& o, msg::ClassCount& c) {
      c.class_id(o.class_id);
      c.count(o.count);
      c.sightings(o.sightings);
    });
    w.neighbours(p.neighbours);
    CopyEach(p.robots, w.robots(), [](const std::string& r, msg::RobotId& id) { id = r; });
    w.neighbour_count(p.neighbour_count);
    w.robot_count(p.robot_count);
    w.category_vectors(p.category_vectors);
    w.category_probability(p.category_probability);
  });
}

void FromWire(const msg::MapQueryReply& in, core::MapQueryReply& out) {
  out.service_time_ns = in.service_time_ns();
  out.uptime_s = in.uptime_s();
  out.keyframes_total = in.keyframes_total();
  out.rejects_total = in.rejects_total();
  out.robot_count = in.robot_count();
  out.reject_pair_count = in.reject_pair_count();
  out.undecodable_total = in.undecodable_total();
  out.resident_bytes = in.resident_bytes();
  out.pending_samples = in.pending_samples();
  out.pending_bytes = in.pending_bytes();
  out.mapping_queue = in.mapping_queue();
  CopyEach(in.undecodable(), out.undecodable,
           [](const msg::UndecodableCount& w, core::UndecodableCount& c) {
             c = {Text(w.writer()), Enum<core::SampleKind>(w.kind()), Text(w.map_id()),
                  Text(w.robot_id()), w.count()};
           });
  CopyEach(in.robots(), out.robots, [](const msg::RobotStatus& w, core::RobotStatus& r) {
    r = {Text(w.map_id()), Text(w.robot_id()), w.keyframes_stored(), w.last_keyframe_id(),
         w.rejects(),      w.ingest_rate_hz(), w.last_seen_ns()};
  });
  CopyEach(in.reject_counts(), out.reject_counts,
           [](const msg::RejectCount& w, core::RejectCount& c) {
             c = {Text(w.robot_id()), Enum<core::RejectReason>(w.reason()), w.count()};
           });
  CopyEach(in.maps(), out.maps, [](const msg::MapInfo& w, core::MapInfo& m) {
    m = {Text(w.map_id()), w.created_ns(), w.keyframes(), w.robots(),
         w.places(),       w.junctions(),  w.edges()};
  });
  CopyEach(in.keyframes(), out.keyframes, [](const msg::KeyframeInfo& w, core::KeyframeInfo& k) {
    k = {Text(w.robot_id()), w.keyframe_id(), w.stamp_ns(),  FromWire(w.pose()),
         Enum<core::TrackingState>(w.tracking()), w.place_id(), w.landmarks(), w.detections()};
  });
  CopyEach(in.places(), out.places, [](const msg::PlaceInfo& w, core::PlaceInfo& p) {
    p.place_id = w.place_id();
    p.category = Text(w.category());
    p.keyframes = w.keyframes();
    p.centroid_x = w.centroid_x();
    p.centroid_y = w.centroid_y();
    p.min_x = w.min_x();
    p.min_y = w.min_y();
    p.max_x = w.max_x();
    p.max_y = w.max_y();
    p.merged_into_id = w.merged_into_id();
    CopyEach(w.objects(), p.objects, [](const msg::ClassCount& c, core::ObjectCount& o) {
      o = {c.class_id(), c.count(), c.sightings()};
    });
    p.neighbours = w.neighbours();
    CopyEach(w.robots(), p.robots, [](const msg::RobotId& id, std::string& r) { r = Text(id); });
    p.neighbour_count = w.neighbour_count();
    p.robot_count = w.robot_count();
    p.category_vectors = w.category_vectors();
    p.category_probability = w.category_probability();
  });
}

void ToWire(const core::LocalizeRequest& in, msg::LocalizeRequest& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.first_node_detected(in.first_node_detected);
  out.first_junction(static_cast<msg::JunctionType>(in.first_junction));
  out.max_hypotheses(in.max_hypotheses);
  CopyEach(in.steps, out.steps(), [](const core::ObservedStep& s, msg::ObservedStep& w) {
    w.junction(static_cast<msg::JunctionType>(s.junction));
    w.turn_rad(s.turn_rad);
    w.travelled_m(s.travelled_m);
    CopyEach(s.objects, w.objects(), [](const core::ObservedObject& o, msg::ObservedObject& c) {
      c.class_id(o.class_id);
      c.d_e_m(o.d_e_m);
      c.d_n_m(o.d_n_m);
      c.visibility(static_cast<char>(o.visibility));
    });
  });
}

void FromWire(const msg::LocalizeRequest& in, core::LocalizeRequest& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.first_node_detected = in.first_node_detected();
  out.first_junction = Enum<core::JunctionType>(in.first_junction());
  out.max_hypotheses = in.max_hypotheses();
  CopyEach(in.steps(), out.steps, [](const msg::ObservedStep& w, core::ObservedStep& s) {
    s.junction = Enum<core::JunctionType>(w.junction());
    s.turn_rad = w.turn_rad();
    s.travelled_m = w.travelled_m();
    CopyEach(w.objects(), s.objects, [](const msg::ObservedObject& c, core::ObservedObject& o) {
      o = {c.class_id(), c.d_e_m(), c.d_n_m(), static_cast<int8_t>(c.visibility())};
    });
  });
}

void ToWire(const core::LocalizeReply& in, msg::LocalizeReply& out) {
  out.error(static_cast<msg::LocalizeError>(in.error));
  CopyEach(in.hypotheses, out.hypotheses(),
           [](const core::PathHypothesis& h, msg::PathHypothesis& w) {
             w.junction_ids(h.junction_ids);
             w.weight(h.weight);
             w.edge_id(h.edge_id);
             w.along_m(h.along_m);
             w.x(h.x);
             w.y(h.y);
           });
}

void FromWire(const msg::LocalizeReply& in, core::LocalizeReply& out) {
  out.error = Enum<core::LocalizeError>(in.error());
  CopyEach(in.hypotheses(), out.hypotheses,
           [](const msg::PathHypothesis& w, core::PathHypothesis& h) {
             h = {w.junction_ids(), w.weight(), w.edge_id(), w.along_m(), w.x(), w.y()};
           });
}

void ToWire(const core::RouteRequest& in, msg::RouteRequest& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.from_kind(static_cast<msg::NodeKind>(in.from_kind));
  out.from_id(in.from_id);
  out.to_kind(static_cast<msg::NodeKind>(in.to_kind));
  out.to_id(in.to_id);
  out.to_class(in.to_class);
  out.avoid_blocked(in.avoid_blocked);
  out.from_by(static_cast<msg::RouteEndKind>(in.from_by));
  out.from_x(in.from_x);
  out.from_y(in.from_y);
  out.to_by(static_cast<msg::RouteEndKind>(in.to_by));
  out.to_x(in.to_x);
  out.to_y(in.to_y);
  out.to_category() = in.to_category;
  CopyEach(in.avoid_nodes, out.avoid_nodes(), [](const core::RouteNodeRef& n, msg::RouteNodeRef& w) {
    w.kind(static_cast<msg::NodeKind>(n.kind));
    w.id(n.id);
  });
  out.avoid_edges(in.avoid_edges);
  out.cost(static_cast<msg::RouteCost>(in.cost));
}

void FromWire(const msg::RouteRequest& in, core::RouteRequest& out) {
  out = {Text(in.map_id()), Text(in.robot_id()), Enum<core::NodeKind>(in.from_kind()),
         in.from_id(),      Enum<core::NodeKind>(in.to_kind()), in.to_id(),
         in.to_class(),     in.avoid_blocked()};
  out.from_by = Enum<core::RouteEndKind>(in.from_by());
  out.from_x = in.from_x();
  out.from_y = in.from_y();
  out.to_by = Enum<core::RouteEndKind>(in.to_by());
  out.to_x = in.to_x();
  out.to_y = in.to_y();
  out.to_category = Text(in.to_category());
  CopyEach(in.avoid_nodes(), out.avoid_nodes, [](const msg::RouteNodeRef& w, core::RouteNodeRef& n) {
    n = {Enum<core::NodeKind>(w.kind()), w.id()};
  });
  out.avoid_edges = in.avoid_edges();
  out.cost = Enum<core::RouteCost>(in.cost());
}

void ToWire(const core::RouteReply& in, msg::RouteReply& out) {
  out.length_m(in.length_m);
  out.error(static_cast<msg::RouteError>(in.error));
  out.cost(in.cost);
  CopyEach(in.steps, out.steps(), [](const core::RouteStep& s, msg::RouteStep& w) {
    w.kind(static_cast<msg::NodeKind>(s.kind));
    w.node_id(s.node_id);
    w.x(s.x);
    w.y(s.y);
    w.length_m(s.length_m);
    w.instruction() = s.instruction;
    w.edge_id(s.edge_id);
  });
}

void FromWire(const msg::RouteReply& in, core::RouteReply& out) {
  out.length_m = in.length_m();
  out.error = Enum<core::RouteError>(in.error());
  out.cost = in.cost();
  CopyEach(in.steps(), out.steps, [](const msg::RouteStep& w, core::RouteStep& s) {
    s = {Enum<core::NodeKind>(w.kind()), w.node_id(), w.x(), w.y(), w.length_m(),
         Text(w.instruction()), w.edge_id()};
  });
}

void ToWire(const core::ConfigReply& in, msg::ConfigReply& out) {
  CopyEach(in.entries, out.entries(), [](const core::ConfigEntry& e, msg::ConfigEntry& w) {
    w.key() = e.key;
    w.value() = e.value;
    w.comment() = e.comment;
  });
}

void FromWire(const msg::ConfigReply& in, core::ConfigReply& out) {
  CopyEach(in.entries(), out.entries, [](const msg::ConfigEntry& w, core::ConfigEntry& e) {
    e = {Text(w.key()), Text(w.value()), Text(w.comment())};
  });
}

void ToWire(const core::JunctionsRequest& in, msg::JunctionsRequest& out) { out.map_id() = in.map_id; }

void FromWire(const msg::JunctionsRequest& in, core::JunctionsRequest& out) { out.map_id = Text(in.map_id()); }

void ToWire(const core::JunctionsReply& in, msg::JunctionsReply& out) {
  CopyEach(in.junctions, out.junctions(), [](const core::JunctionInfo& j, msg::JunctionInfo& w) {
    w.junction_id(j.junction_id);
    w.type(static_cast<msg::JunctionType>(j.type));
    w.x(j.x);
    w.y(j.y);
    w.observations(j.observations);
    w.place_id(j.place_id);
    w.origin(static_cast<msg::JunctionOrigin>(j.origin));
    w.matched_id(j.matched_id);
  });
  CopyEach(in.edges, out.edges(), [](const core::CorridorEdgeInfo& e, msg::CorridorEdgeInfo& w) {
    w.edge_id(e.edge_id);
    w.from_id(e.from_id);
    w.to_id(e.to_id);
    w.length_m(e.length_m);
    w.heading_change_rad(e.heading_change_rad);
    w.traversals(e.traversals);
    w.width_m(e.width_m);
  });
  out.junction_count(in.junction_count);
  out.edge_count(in.edge_count);
}

void FromWire(const msg::JunctionsReply& in, core::JunctionsReply& out) {
  CopyEach(in.junctions(), out.junctions, [](const msg::JunctionInfo& w, core::JunctionInfo& j) {
    j = {w.junction_id(), Enum<core::JunctionType>(w.type()), w.x(), w.y(), w.observations(), w.place_id(),
         Enum<core::JunctionOrigin>(w.origin()), w.matched_id()};
  });
  CopyEach(in.edges(), out.edges, [](const msg::CorridorEdgeInfo& w, core::CorridorEdgeInfo& e) {
    e = {w.edge_id(), w.from_id(), w.to_id(), w.length_m(), w.heading_change_rad(), w.traversals(), w.width_m()};
  });
  out.junction_count = in.junction_count();
  out.edge_count = in.edge_count();
}

void ToWire(const core::SnapshotRequest& in, msg::SnapshotRequest& out) {
  out.map_id() = in.map_id;
  out.snapshot_id(in.snapshot_id);
  out.chunk_index(in.chunk_index);
}

void FromWire(const msg::SnapshotRequest& in, core::SnapshotRequest& out) {
  out = {Text(in.map_id()), in.snapshot_id(), in.chunk_index()};
}

void ToWire(const core::SnapshotReply& in, msg::SnapshotReply& out) {
  out.snapshot_id(in.snapshot_id);
  out.total_bytes(in.total_bytes);
  out.chunk_count(in.chunk_count);
  out.chunk_index(in.chunk_index);
  out.chunk(in.chunk);
}

void FromWire(const msg::SnapshotReply& in, core::SnapshotReply& out) {
  out.snapshot_id = in.snapshot_id();
  out.total_bytes = in.total_bytes();
  out.chunk_count = in.chunk_count();
  out.chunk_index = in.chunk_index();
  out.chunk = in.chunk();
}

void ToWire(const core::ImportRequest& in, msg::ImportRequest& out) {
  out.map_id() = in.map_id;
  out.upload_id(in.upload_id);
  out.chunk_index(in.chunk_index);
  out.chunk_count(in.chunk_count);
  out.total_bytes(in.total_bytes);
  out.chunk(in.chunk);
}

void FromWire(const msg::ImportRequest& in, core::ImportRequest& out) {
  out.map_id = Text(in.map_id());
  out.upload_id = in.upload_id();
  out.chunk_index = in.chunk_index();
  out.chunk_count = in.chunk_count();
  out.total_bytes = in.total_bytes();
  out.chunk = in.chunk();
}

void ToWire(const core::ImportReply& in, msg::ImportReply& out) {
  out.chunks_received(in.chunks_received);
  out.imported(in.imported);
  out.places(in.places);
  out.junctions(in.junctions);
  out.keyframes(in.keyframes);
}

void FromWire(const msg::ImportReply& in, core::ImportReply& out) {
  out.chunks_received = in.chunks_received();
  out.imported = in.imported();
  out.places = in.places();
  out.junctions = in.junctions();
  out.keyframes = in.keyframes();
}

void ToWire(const core::ImportPriorRequest& in, msg::ImportPriorRequest& out) {
  out.map_id() = in.map_id;
  out.source() = in.source;
  CopyEach(in.junctions, out.junctions(), [](const core::PriorJunction& j, msg::PriorJunction& w) {
    w.type(static_cast<msg::JunctionType>(j.type));
    w.x(j.x);
    w.y(j.y);
  });
  CopyEach(in.corridors, out.corridors(), [](const core::PriorCorridor& c, msg::PriorCorridor& w) {
    w.from_index(c.from_index);
    w.to_index(c.to_index);
    w.length_m(c.length_m);
    w.width_m(c.width_m);
  });
}

void FromWire(const msg::ImportPriorRequest& in, core::ImportPriorRequest& out) {
  out.map_id = Text(in.map_id());
  out.source = Text(in.source());
  CopyEach(in.junctions(), out.junctions, [](const msg::PriorJunction& w, core::PriorJunction& j) {
    j = {Enum<core::JunctionType>(w.type()), w.x(), w.y()};
  });
  CopyEach(in.corridors(), out.corridors, [](const msg::PriorCorridor& w, core::PriorCorridor& c) {
    c = {w.from_index(), w.to_index(), w.length_m(), w.width_m()};
  });
}

void ToWire(const core::ImportPriorReply& in, msg::ImportPriorReply& out) {
  out.junctions(in.junctions);
  out.corridors(in.corridors);
}

void FromWire(const msg::ImportPriorReply& in, core::ImportPriorReply& out) {
  out.junctions = in.junctions();
  out.corridors = in.corridors();
}

}  // namespace placegraph::transport::fastdds
