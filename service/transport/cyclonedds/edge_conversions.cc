// Cyclone DDS field copies of the edge service's request and reply (placegraph edge).
#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/wire_fields.h"

namespace placegraph::transport::cyclonedds {

using namespace wire;

void ToWire(const core::EdgeRequest& in, placegraph_msg_EdgeRequest& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  out.command = ToEnum<placegraph_msg_EdgeCommand>(in.command);
  out.edge_id = in.edge_id;
  CopyString(in.robot_id, out.robot_id);
  CopyString(in.reason, out.reason);
}

void FromWire(const placegraph_msg_EdgeRequest& in, core::EdgeRequest& out) {
  out = {Text(in.map_id), Enum<core::EdgeCommand>(in.command), in.edge_id, Text(in.robot_id), Text(in.reason)};
}

void ToWire(const core::EdgeReply& in, placegraph_msg_EdgeReply& out, WireBuffers& buffers) {
  ToWireEach(in.edges, out.edges, buffers, [](const core::EdgeListing& e, placegraph_msg_EdgeListing& w) {
    w.edge_id = e.edge_id;
    w.from_kind = ToEnum<placegraph_msg_NodeKind>(e.from_kind);
    w.from_id = e.from_id;
    w.to_kind = ToEnum<placegraph_msg_NodeKind>(e.to_kind);
    w.to_id = e.to_id;
    w.length_m = e.length_m;
    w.traversals = e.traversals;
    w.blocked = e.blocked;
    CopyString(e.reason, w.reason);
    CopyString(e.changed_by, w.changed_by);
    w.changed_ns = e.changed_ns;
    w.timed_traversals = e.timed_traversals;
    w.mean_s = e.mean_s;
    w.p50_s = e.p50_s;
    w.p90_s = e.p90_s;
  });
  ToWireEach(in.restrictions, out.restrictions, buffers,
             [](const core::EdgeRestrictionInfo& r, placegraph_msg_EdgeRestrictionInfo& w) {
               w.edge_id = r.edge_id;
               CopyString(r.robot_id, w.robot_id);
               CopyString(r.reason, w.reason);
             });
}

void FromWire(const placegraph_msg_EdgeReply& in, core::EdgeReply& out) {
  FromWireEach(in.edges, out.edges, [](const placegraph_msg_EdgeListing& w, core::EdgeListing& e) {
    e = {w.edge_id, Enum<core::NodeKind>(w.from_kind), w.from_id,      Enum<core::NodeKind>(w.to_kind),
         w.to_id,   w.length_m,                        w.traversals,   w.blocked,
         Text(w.reason), Text(w.changed_by),           w.changed_ns,   w.timed_traversals,
         w.mean_s,  w.p50_s,                           w.p90_s};
  });
  FromWireEach(in.restrictions, out.restrictions,
               [](const placegraph_msg_EdgeRestrictionInfo& w, core::EdgeRestrictionInfo& r) {
                 r = {w.edge_id, Text(w.robot_id), Text(w.reason)};
               });
}

}  // namespace placegraph::transport::cyclonedds
