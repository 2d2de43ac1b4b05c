// Converts placegraph's core value types to and from the idlc-generated C types of
// idl/placegraph.idl. CycloneDdsTransport calls ToWire before every write and FromWire on every
// sample it takes.
//
// ToWire checks every IDL bound (string<64> ids, sequence bounds, string<256> texts, enum ranges)
// and returns kInvalidArgument naming the field and the bound; `out` is then half-written and must
// not be sent. `out` borrows the sequences of `in` and arrays held by `buffers`: it may be written
// only while both are alive and unchanged (dds_write serializes it at once).
// FromWire returns kInvalidArgument when an enum value is outside the IDL's list (a peer built
// from a newer IDL, or garbage); the caller drops and counts such a sample. Cyclone itself drops a
// sample whose strings or sequences exceed the IDL's bounds before it gets here.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_

#include "placegraph.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/cyclonedds/wire_fields.h"
#include "service/transport/reply_cache.h"

namespace placegraph::transport::cyclonedds {

// ---------------------------------------------------------------- topics (robot -> service)
Status ToWire(const core::Keyframe& in, placegraph_msg_Keyframe& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_Keyframe& in, core::Keyframe& out);
Status ToWire(const core::DetectionSet& in, placegraph_msg_DetectionSet& out,
              WireBuffers& buffers);
Status FromWire(const placegraph_msg_DetectionSet& in, core::DetectionSet& out);
Status ToWire(const core::Scan& in, placegraph_msg_Scan& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_Scan& in, core::Scan& out);
Status ToWire(const core::LoopClosure& in, placegraph_msg_LoopClosure& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_LoopClosure& in, core::LoopClosure& out);

// ---------------------------------------------------------------- topics (service -> robots)
Status ToWire(const core::Ack& in, placegraph_msg_Ack& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_Ack& in, core::Ack& out);
Status ToWire(const core::Reject& in, placegraph_msg_Reject& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_Reject& in, core::Reject& out);
Status ToWire(const core::MapEvent& in, placegraph_msg_MapEvent& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_MapEvent& in, core::MapEvent& out);

// ---------------------------------------------------------------- request / reply
Status ToWire(const Correlation& correlation, placegraph_msg_RequestHeader& out);
Correlation CorrelationOf(const placegraph_msg_RequestHeader& header);
Correlation CorrelationOf(const placegraph_msg_ReplyHeader& header);
// The reply header of `status` echoing `correlation`; a message over 256 characters is cut.
void ToWire(const Status& status, const Correlation& correlation, placegraph_msg_ReplyHeader& out);

// Requests: the header is written from `correlation`.
Status ToWire(const core::MapQueryRequest& in, const Correlation& correlation,
              placegraph_msg_MapQueryRequest& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_MapQueryRequest& in, core::MapQueryRequest& out);
Status ToWire(const core::LocalizeRequest& in, const Correlation& correlation,
              placegraph_msg_LocalizeRequest& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_LocalizeRequest& in, core::LocalizeRequest& out);
Status ToWire(const core::RouteRequest& in, const Correlation& correlation,
              placegraph_msg_RouteRequest& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_RouteRequest& in, core::RouteRequest& out);

// Replies: `in.status` goes to the header's error and message; the header echoes `correlation`.
Status ToWire(const core::MapQueryReply& in, const Correlation& correlation,
              placegraph_msg_MapQueryReply& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_MapQueryReply& in, core::MapQueryReply& out);
Status ToWire(const core::LocalizeReply& in, const Correlation& correlation,
              placegraph_msg_LocalizeReply& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_LocalizeReply& in, core::LocalizeReply& out);
Status ToWire(const core::RouteReply& in, const Correlation& correlation,
              placegraph_msg_RouteReply& out, WireBuffers& buffers);
Status FromWire(const placegraph_msg_RouteReply& in, core::RouteReply& out);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_
