// Copies placegraph's core value types to and from the idlc-generated C types of
// idl/placegraph.idl, field by field. The Participant's writers call CopyToWire before every
// write, its readers CopyFromWire on every sample they take. Nothing is checked here:
// DdsTransport checks every bound before a write and every enum after a read (wire_bounds.h);
// Cyclone itself drops a received sample whose strings or sequences exceed the IDL's bounds.
// A written sample borrows the sequences of its core value and arrays held by `buffers`: it may
// be written only while both are alive and unchanged (dds_write serializes it at once).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_

#include <memory>
#include <type_traits>
#include <vector>

#include "placegraph.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/core/status.h"
#include "service/transport/cyclonedds/wire_types.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/reply_cache.h"

namespace placegraph::transport::cyclonedds {

// Owns the arrays a converted sample points into when a core field has no layout-compatible
// buffer to lend (nested sequences, converted elements). Lives as long as the wire sample is used.
class WireBuffers {
 public:
  // A value-initialised array of `count` C structs (all zero).
  template <typename T>
  T* Allocate(size_t count) {
    static_assert(std::is_trivially_copyable_v<T>, "C wire types only");
    if (count == 0) return nullptr;
    std::shared_ptr<T[]> block(new T[count]());
    T* data = block.get();
    blocks_.push_back(std::move(block));
    return data;
  }

 private:
  std::vector<std::shared_ptr<void>> blocks_;
};

void ToWire(const core::Keyframe& in, placegraph_msg_Keyframe& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_Keyframe& in, core::Keyframe& out);
void ToWire(const core::DetectionSet& in, placegraph_msg_DetectionSet& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_DetectionSet& in, core::DetectionSet& out);
void ToWire(const core::Scan& in, placegraph_msg_Scan& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_Scan& in, core::Scan& out);
void ToWire(const core::LoopClosure& in, placegraph_msg_LoopClosure& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_LoopClosure& in, core::LoopClosure& out);
void ToWire(const core::CategoryVector& in, placegraph_msg_CategoryVector& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_CategoryVector& in, core::CategoryVector& out);
void ToWire(const core::Ack& in, placegraph_msg_Ack& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_Ack& in, core::Ack& out);
void ToWire(const core::Reject& in, placegraph_msg_Reject& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_Reject& in, core::Reject& out);
void ToWire(const core::MapEvent& in, placegraph_msg_MapEvent& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_MapEvent& in, core::MapEvent& out);
void ToWire(const core::EdgeStateReport& in, placegraph_msg_EdgeStateReport& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_EdgeStateReport& in, core::EdgeStateReport& out);
// Requests and replies: the payload only (the header is CopyToWire's).
void ToWire(const core::MapQueryRequest& in, placegraph_msg_MapQueryRequest& out,
            WireBuffers& buffers);
void FromWire(const placegraph_msg_MapQueryRequest& in, core::MapQueryRequest& out);
void ToWire(const core::LocalizeRequest& in, placegraph_msg_LocalizeRequest& out,
            WireBuffers& buffers);
void FromWire(const placegraph_msg_LocalizeRequest& in, core::LocalizeRequest& out);
void ToWire(const core::RouteRequest& in, placegraph_msg_RouteRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_RouteRequest& in, core::RouteRequest& out);
void ToWire(const core::MapQueryReply& in, placegraph_msg_MapQueryReply& out,
            WireBuffers& buffers);
void FromWire(const placegraph_msg_MapQueryReply& in, core::MapQueryReply& out);
void ToWire(const core::LocalizeReply& in, placegraph_msg_LocalizeReply& out,
            WireBuffers& buffers);
void FromWire(const placegraph_msg_LocalizeReply& in, core::LocalizeReply& out);
void ToWire(const core::RouteReply& in, placegraph_msg_RouteReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_RouteReply& in, core::RouteReply& out);
inline void ToWire(const core::ConfigRequest&, placegraph_msg_ConfigRequest&, WireBuffers&) {}
inline void FromWire(const placegraph_msg_ConfigRequest&, core::ConfigRequest&) {}  // header only
void ToWire(const core::ConfigReply& in, placegraph_msg_ConfigReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_ConfigReply& in, core::ConfigReply& out);
void ToWire(const core::JunctionsRequest& in, placegraph_msg_JunctionsRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_JunctionsRequest& in, core::JunctionsRequest& out);
void ToWire(const core::JunctionsReply& in, placegraph_msg_JunctionsReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_JunctionsReply& in, core::JunctionsReply& out);
void ToWire(const core::SnapshotRequest& in, placegraph_msg_SnapshotRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_SnapshotRequest& in, core::SnapshotRequest& out);
void ToWire(const core::SnapshotReply& in, placegraph_msg_SnapshotReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_SnapshotReply& in, core::SnapshotReply& out);
void ToWire(const core::ImportRequest& in, placegraph_msg_ImportRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_ImportRequest& in, core::ImportRequest& out);
void ToWire(const core::ImportReply& in, placegraph_msg_ImportReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_ImportReply& in, core::ImportReply& out);
void ToWire(const core::ImportPriorRequest& in, placegraph_msg_ImportPriorRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_ImportPriorRequest& in, core::ImportPriorRequest& out);
void ToWire(const core::ImportPriorReply& in, placegraph_msg_ImportPriorReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_ImportPriorReply& in, core::ImportPriorReply& out);
// edge_conversions.cc
void ToWire(const core::EdgeRequest& in, placegraph_msg_EdgeRequest& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_EdgeRequest& in, core::EdgeRequest& out);
void ToWire(const core::EdgeReply& in, placegraph_msg_EdgeReply& out, WireBuffers& buffers);
void FromWire(const placegraph_msg_EdgeReply& in, core::EdgeReply& out);

void ToWire(const Correlation& correlation, placegraph_msg_RequestHeader& out);
// The reply header of `status` echoing `correlation`; a message over 256 characters is cut.
void ToWire(const Status& status, const Correlation& correlation, placegraph_msg_ReplyHeader& out);
Correlation CorrelationOf(const placegraph_msg_RequestHeader& header);
Correlation CorrelationOf(const placegraph_msg_ReplyHeader& header);
// An error code this build does not know becomes kInternal naming the code.
Status StatusFromWire(const placegraph_msg_ReplyHeader& in);

// The whole sample: payload, and the header of a request (from `correlation`) or reply (from
// `correlation` and in.status). `out` must be zero-initialised.
template <typename Core>
void CopyToWire(const Core& in, const Correlation& correlation, WireOf<Core>& out,
                WireBuffers& buffers) {
  if constexpr (kIsReply<Core>) {
    ToWire(in.status, correlation, out.header);
  } else if constexpr (kHasHeader<Core>) {
    ToWire(correlation, out.header);
  }
  ToWire(in, out, buffers);
}

// The whole sample; returns the header's correlation (empty for topic messages).
template <typename Core>
Correlation CopyFromWire(const WireOf<Core>& in, Core& out) {
  FromWire(in, out);
  if constexpr (kIsReply<Core>) out.status = StatusFromWire(in.header);
  if constexpr (kHasHeader<Core>) {
    return CorrelationOf(in.header);
  } else {
    return {};
  }
}

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CONVERSIONS_H_
