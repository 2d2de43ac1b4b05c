// Fast DDS field copies of the edge service's request and reply (placegraph edge).
#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
using namespace wire;

void ToWire(const core::EdgeRequest& in, msg::EdgeRequest& out) {
  out.map_id() = in.map_id;
  out.command(static_cast<msg::EdgeCommand>(in.command));
  out.edge_id(in.edge_id);
  out.robot_id() = in.robot_id;
  out.reason() = in.reason;
}

void FromWire(const msg::EdgeRequest& in, core::EdgeRequest& out) {
  out = {Text(in.map_id()), Enum<core::EdgeCommand>(in.command()), in.edge_id(), Text(in.robot_id()), Text(in.reason())};
}

void ToWire(const core::EdgeReply& in, msg::EdgeReply& out) {
  CopyEach(in.edges, out.edges(), [](const core::EdgeListing& e, msg::EdgeListing& w) {
    w.edge_id(e.edge_id);
    w.from_kind(static_cast<msg::NodeKind>(e.from_kind));
    w.from_id(e.from_id);
    w.to_kind(static_cast<msg::NodeKind>(e.to_kind));
    w.to_id(e.to_id);
    w.length_m(e.length_m);
    w.traversals(e.traversals);
    w.blocked(e.blocked);
    w.reason() = e.reason;
    w.changed_by() = e.changed_by;
    w.changed_ns(e.changed_ns);
    w.timed_traversals(e.timed_traversals);
    w.mean_s(e.mean_s);
    w.p50_s(e.p50_s);
    w.p90_s(e.p90_s);
  });
  CopyEach(in.restrictions, out.restrictions(), [](const core::EdgeRestrictionInfo& r, msg::EdgeRestrictionInfo& w) {
    w.edge_id(r.edge_id);
    w.robot_id() = r.robot_id;
    w.reason() = r.reason;
  });
}

void FromWire(const msg::EdgeReply& in, core::EdgeReply& out) {
  CopyEach(in.edges(), out.edges, [](const msg::EdgeListing& w, core::EdgeListing& e) {
    e = {w.edge_id(),    Enum<core::NodeKind>(w.from_kind()), w.from_id(),          Enum<core::NodeKind>(w.to_kind()),
         w.to_id(),      w.length_m(),                        w.traversals(),       w.blocked(),
         Text(w.reason()), Text(w.changed_by()),              w.changed_ns(),       w.timed_traversals(),
         w.mean_s(),     w.p50_s(),                           w.p90_s()};
  });
  CopyEach(in.restrictions(), out.restrictions, [](const msg::EdgeRestrictionInfo& w, core::EdgeRestrictionInfo& r) {
    r = {w.edge_id(), Text(w.robot_id()), Text(w.reason())};
  });
}

}  // namespace placegraph::transport::fastdds
