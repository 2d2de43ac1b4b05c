// Converts placegraph's core value types to and from the fastddsgen types of idl/placegraph.idl.
// FastDdsTransport calls ToWire before every write and FromWire on every sample it takes.
//
// ToWire checks every IDL bound (string<64> ids, sequence bounds, string<256> texts, enum ranges)
// and returns kInvalidArgument naming the field and the bound; `out` is then half-written and must
// not be sent. Fast DDS itself does not check bounds on write, and a reader drops (or a writer
// aborts on) a sample that exceeds its type's maximum size, so nothing over-long may reach it.
// FromWire returns kInvalidArgument when an enum value is outside the IDL's list (a peer built
// from a newer IDL, or garbage); the caller drops and counts such a sample.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_

#include <cstdint>
#include <string>

#include "placegraph.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/reply_cache.h"

namespace placegraph::transport::fastdds {

// Correlation (what RequestHeader carries and ReplyHeader echoes) is reply_cache.h's, shared with
// the Cyclone DDS adapter.

// ---------------------------------------------------------------- topics (robot -> service)
Status ToWire(const core::Keyframe& in, msg::Keyframe& out);
Status FromWire(const msg::Keyframe& in, core::Keyframe& out);
Status ToWire(const core::DetectionSet& in, msg::DetectionSet& out);
Status FromWire(const msg::DetectionSet& in, core::DetectionSet& out);
Status ToWire(const core::Scan& in, msg::Scan& out);
Status FromWire(const msg::Scan& in, core::Scan& out);
Status ToWire(const core::LoopClosure& in, msg::LoopClosure& out);
Status FromWire(const msg::LoopClosure& in, core::LoopClosure& out);

// ---------------------------------------------------------------- topics (service -> robots)
Status ToWire(const core::Ack& in, msg::Ack& out);
Status FromWire(const msg::Ack& in, core::Ack& out);
Status ToWire(const core::Reject& in, msg::Reject& out);
Status FromWire(const msg::Reject& in, core::Reject& out);
Status ToWire(const core::MapEvent& in, msg::MapEvent& out);
Status FromWire(const msg::MapEvent& in, core::MapEvent& out);

// ---------------------------------------------------------------- request / reply
Status ToWire(const Correlation& correlation, msg::RequestHeader& out);
Correlation CorrelationOf(const msg::RequestHeader& header);
Correlation CorrelationOf(const msg::ReplyHeader& header);
// The reply header of `status` echoing `correlation`; a message over 256 characters is cut.
void ToWire(const Status& status, const Correlation& correlation, msg::ReplyHeader& out);

// Requests: the header is written from `correlation`.
Status ToWire(const core::MapQueryRequest& in, const Correlation& correlation,
              msg::MapQueryRequest& out);
Status FromWire(const msg::MapQueryRequest& in, core::MapQueryRequest& out);
Status ToWire(const core::LocalizeRequest& in, const Correlation& correlation,
              msg::LocalizeRequest& out);
Status FromWire(const msg::LocalizeRequest& in, core::LocalizeRequest& out);
Status ToWire(const core::RouteRequest& in, const Correlation& correlation, msg::RouteRequest& out);
Status FromWire(const msg::RouteRequest& in, core::RouteRequest& out);

// Replies: `in.status` goes to the header's error and message; the header echoes `correlation`.
Status ToWire(const core::MapQueryReply& in, const Correlation& correlation,
              msg::MapQueryReply& out);
Status FromWire(const msg::MapQueryReply& in, core::MapQueryReply& out);
Status ToWire(const core::LocalizeReply& in, const Correlation& correlation,
              msg::LocalizeReply& out);
Status FromWire(const msg::LocalizeReply& in, core::LocalizeReply& out);
Status ToWire(const core::RouteReply& in, const Correlation& correlation, msg::RouteReply& out);
Status FromWire(const msg::RouteReply& in, core::RouteReply& out);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_
