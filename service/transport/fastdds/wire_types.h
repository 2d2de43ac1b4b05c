// Which fastddsgen type carries each core message, and compile-time dispatch from a Topic or
// Service value to its core types. Used by FastDdsTransport to build its typed endpoints.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "placegraphPubSubTypes.h"
#include "service/transport/message_dispatch.h"
#include "service/transport/transport_interface.h"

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
PLACEGRAPH_WIRE_TYPE(MapQueryRequest, MapQueryRequest);
PLACEGRAPH_WIRE_TYPE(MapQueryReply, MapQueryReply);
PLACEGRAPH_WIRE_TYPE(LocalizeRequest, LocalizeRequest);
PLACEGRAPH_WIRE_TYPE(LocalizeReply, LocalizeReply);
PLACEGRAPH_WIRE_TYPE(RouteRequest, RouteRequest);
PLACEGRAPH_WIRE_TYPE(RouteReply, RouteReply);

#undef PLACEGRAPH_WIRE_TYPE

template <typename Core>
using WireOf = typename WireType<Core>::Wire;

template <typename Core>
eprosima::fastdds::dds::TypeSupport TypeSupportOf() {
  return eprosima::fastdds::dds::TypeSupport(new typename WireType<Core>::PubSub());
}

// ForTopicType, ForServiceType and ReplyOf, the dispatch from a Topic or Service to its core
// types, are message_dispatch.h's (shared with the Cyclone DDS adapter).

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_TYPES_H_
