// Which fastddsgen type carries each core message. Used by this adapter's Participant to build
// its typed endpoints (the dispatch from a wire type index to the core type is message_dispatch.h's).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "placegraphPubSubTypes.h"
#include "service/core/edge_queries.h"
#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"

namespace placegraph::transport::fastdds {

template <typename Core>
struct WireType;

#define PLACEGRAPH_WIRE_TYPE(CoreType, WireName) \
  template <>                                    \
  struct WireType<core::CoreType> {              \
    using Wire = msg::WireName;                  \
    using PubSub = msg::WireName##PubSubType;    \
  }

PLACEGRAPH_WIRE_TYPE(Keyframe, Keyframe);
PLACEGRAPH_WIRE_TYPE(DetectionSet, DetectionSet);
PLACEGRAPH_WIRE_TYPE(Scan, Scan);
PLACEGRAPH_WIRE_TYPE(LoopClosure, LoopClosure);
PLACEGRAPH_WIRE_TYPE(Ack, Ack);
PLACEGRAPH_WIRE_TYPE(Reject, Reject);
PLACEGRAPH_WIRE_TYPE(MapEvent, MapEvent);
PLACEGRAPH_WIRE_TYPE(EdgeStateReport, EdgeStateReport);
PLACEGRAPH_WIRE_TYPE(CategoryVector, CategoryVector);
PLACEGRAPH_WIRE_TYPE(MapQueryRequest, MapQueryRequest);
PLACEGRAPH_WIRE_TYPE(MapQueryReply, MapQueryReply);
PLACEGRAPH_WIRE_TYPE(LocalizeRequest, LocalizeRequest);
PLACEGRAPH_WIRE_TYPE(LocalizeReply, LocalizeReply);
PLACEGRAPH_WIRE_TYPE(RouteRequest, RouteRequest);
PLACEGRAPH_WIRE_TYPE(RouteReply, RouteReply);
PLACEGRAPH_WIRE_TYPE(ConfigRequest, ConfigRequest);
PLACEGRAPH_WIRE_TYPE(ConfigReply, ConfigReply);
PLACEGRAPH_WIRE_TYPE(JunctionsRequest, JunctionsRequest);
PLACEGRAPH_WIRE_TYPE(JunctionsReply, JunctionsReply);
PLACEGRAPH_WIRE_TYPE(SnapshotRequest, SnapshotRequest);
PLACEGRAPH_WIRE_TYPE(SnapshotReply, SnapshotReply);
PLACEGRAPH_WIRE_TYPE(ImportRequest, ImportRequest);
PLACEGRAPH_WIRE_TYPE(ImportReply, ImportReply);
PLACEGRAPH_WIRE_TYPE(ImportPriorRequest, ImportPriorRequest);
PLACEGRAPH_WIRE_TYPE(ImportPriorReply, ImportPriorReply);
PLACEGRAPH_WIRE_TYPE(EdgeRequest, EdgeRequest);
PLACEGRAPH_WIRE_TYPE(EdgeReply, EdgeReply);

#undef PLACEGRAPH_WIRE_TYPE

template <typename Core>
using WireOf = typename WireType<Core>::Wire;


}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
