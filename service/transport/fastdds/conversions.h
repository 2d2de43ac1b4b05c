// Copies placegraph's core value types to and from the fastddsgen types of idl/placegraph.idl,
// field by field. The Participant's writers call CopyToWire before every write, its readers
// CopyFromWire on every sample they take. Nothing is checked here: DdsTransport checks every
// bound before a write and every enum after a read (wire_bounds.h). Fast DDS reads sequences of
// any length and cuts strings at their bound; the daemon rejects what is too long.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_

#include "placegraph.h"
#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/reply_cache.h"
#include "service/transport/fastdds/wire_types.h"

namespace placegraph::transport::fastdds {

void ToWire(const core::Keyframe& in, msg::Keyframe& out);
void FromWire(const msg::Keyframe& in, core::Keyframe& out);
void ToWire(const core::DetectionSet& in, msg::DetectionSet& out);
void FromWire(const msg::DetectionSet& in, core::DetectionSet& out);
void ToWire(const core::Scan& in, msg::Scan& out);
void FromWire(const msg::Scan& in, core::Scan& out);
void ToWire(const core::LoopClosure& in, msg::LoopClosure& out);
void FromWire(const msg::LoopClosure& in, core::LoopClosure& out);
void ToWire(const core::CategoryVector& in, msg::CategoryVector& out);
void FromWire(const msg::CategoryVector& in, core::CategoryVector& out);
void ToWire(const core::Ack& in, msg::Ack& out);
void FromWire(const msg::Ack& in, core::Ack& out);
void ToWire(const core::Reject& in, msg::Reject& out);
void FromWire(const msg::Reject& in, core::Reject& out);
void ToWire(const core::MapEvent& in, msg::MapEvent& out);
void FromWire(const msg::MapEvent& in, core::MapEvent& out);
void ToWire(const core::EdgeStateReport& in, msg::EdgeStateReport& out);
void FromWire(const msg::EdgeStateReport& in, core::EdgeStateReport& out);
// Requests and replies: the payload only (the header is CopyToWire's).
void ToWire(const core::MapQueryRequest& in, msg::MapQueryRequest& out);
void FromWire(const msg::MapQueryRequest& in, core::MapQueryRequest& out);
void ToWire(const core::LocalizeRequest& in, msg::LocalizeRequest& out);
void FromWire(const msg::LocalizeRequest& in, core::LocalizeRequest& out);
void ToWire(const core::RouteRequest& in, msg::RouteRequest& out);
void FromWire(const msg::RouteRequest& in, core::RouteRequest& out);
void ToWire(const core::MapQueryReply& in, msg::MapQueryReply& out);
void FromWire(const msg::MapQueryReply& in, core::MapQueryReply& out);
void ToWire(const core::LocalizeReply& in, msg::LocalizeReply& out);
void FromWire(const msg::LocalizeReply& in, core::LocalizeReply& out);
void ToWire(const core::RouteReply& in, msg::RouteReply& out);
void FromWire(const msg::RouteReply& in, core::RouteReply& out);
inline void ToWire(const core::ConfigRequest&, msg::ConfigRequest&) {}  // the header only
inline void FromWire(const msg::ConfigRequest&, core::ConfigRequest&) {}
void ToWire(const core::ConfigReply& in, msg::ConfigReply& out);
void FromWire(const msg::ConfigReply& in, core::ConfigReply& out);
void ToWire(const core::JunctionsRequest& in, msg::JunctionsRequest& out);
void FromWire(const msg::JunctionsRequest& in, core::JunctionsRequest& out);
void ToWire(const core::JunctionsReply& in, msg::JunctionsReply& out);
void FromWire(const msg::JunctionsReply& in, core::JunctionsReply& out);
void ToWire(const core::SnapshotRequest& in, msg::SnapshotRequest& out);
void FromWire(const msg::SnapshotRequest& in, core::SnapshotRequest& out);
void ToWire(const core::SnapshotReply& in, msg::SnapshotReply& out);
void FromWire(const msg::SnapshotReply& in, core::SnapshotReply& out);
void ToWire(const core::ImportRequest& in, msg::ImportRequest& out);
void FromWire(const msg::ImportRequest& in, core::ImportRequest& out);
void ToWire(const core::ImportReply& in, msg::ImportReply& out);
void FromWire(const msg::ImportReply& in, core::ImportReply& out);
void ToWire(const core::ImportPriorRequest& in, msg::ImportPriorRequest& out);
void FromWire(const msg::ImportPriorRequest& in, core::ImportPriorRequest& out);
void ToWire(const core::ImportPriorReply& in, msg::ImportPriorReply& out);
void FromWire(const msg::ImportPriorReply& in, core::ImportPriorReply& out);
// edge_conversions.cc
void ToWire(const core::EdgeRequest& in, msg::EdgeRequest& out);
void FromWire(const msg::EdgeRequest& in, core::EdgeRequest& out);
void ToWire(const core::EdgeReply& in, msg::EdgeReply& out);
void FromWire(const msg::EdgeReply& in, core::EdgeReply& out);

void ToWire(const Correlation& correlation, msg::RequestHeader& out);
// The reply header of `status` echoing `correlation`; a message over 256 characters is cut.
void ToWire(const Status& status, const Correlation& correlation, msg::ReplyHeader& out);
Correlation CorrelationOf(const msg::RequestHeader& header);
Correlation CorrelationOf(const msg::ReplyHeader& header);
// An error code this build does not know becomes kInternal naming the code.
Status StatusFromWire(const msg::ReplyHeader& in);

// The whole sample: payload, and the header of a request (from `correlation`) or reply (from
// `correlation` and in.status).
template <typename Core>
void CopyToWire(const Core& in, const Correlation& correlation, WireOf<Core>& out) {
  if constexpr (kIsReply<Core>) {
    ToWire(in.status, correlation, out.header());
  } else if constexpr (kHasHeader<Core>) {
    ToWire(correlation, out.header());
  }
  ToWire(in, out);
}

// The whole sample; returns the header's correlation (empty for topic messages).
template <typename Core>
Correlation CopyFromWire(const WireOf<Core>& in, Core& out) {
  FromWire(in, out);
  if constexpr (kIsReply<Core>) out.status = StatusFromWire(in.header());
  if constexpr (kHasHeader<Core>) {
    return CorrelationOf(in.header());
  } else {
    return {};
  }
}

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_CONVERSIONS_H_
