// Which idlc-generated C type (and topic descriptor) carries each core message. Used by this
// adapter's Participant and conversions; the generated header is reachable from this folder only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_TYPES_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_TYPES_H_

#include <dds/dds.h>

#include "placegraph.h"
#include "service/core/edge_queries.h"
#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/service_messages.h"

namespace placegraph::transport::cyclonedds {

template <typename Core>
struct WireType;

#define PLACEGRAPH_CYCLONE_WIRE_TYPE(CoreType)                    \
  template <>                                                     \
  struct WireType<core::CoreType> {                               \
    using Wire = placegraph_msg_##CoreType;                       \
    static const dds_topic_descriptor_t* Descriptor() {           \
      return &placegraph_msg_##CoreType##_desc;                   \
    }                                                             \
  }

PLACEGRAPH_CYCLONE_WIRE_TYPE(Keyframe);
PLACEGRAPH_CYCLONE_WIRE_TYPE(DetectionSet);
PLACEGRAPH_CYCLONE_WIRE_TYPE(Scan);
PLACEGRAPH_CYCLONE_WIRE_TYPE(LoopClosure);
PLACEGRAPH_CYCLONE_WIRE_TYPE(Ack);
PLACEGRAPH_CYCLONE_WIRE_TYPE(Reject);
PLACEGRAPH_CYCLONE_WIRE_TYPE(MapEvent);
PLACEGRAPH_CYCLONE_WIRE_TYPE(EdgeStateReport);
PLACEGRAPH_CYCLONE_WIRE_TYPE(CategoryVector);
PLACEGRAPH_CYCLONE_WIRE_TYPE(MapQueryRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(MapQueryReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(LocalizeRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(LocalizeReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(RouteRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(RouteReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ConfigRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ConfigReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(JunctionsRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(JunctionsReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(SnapshotRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(SnapshotReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ImportRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ImportReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ImportPriorRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(ImportPriorReply);
PLACEGRAPH_CYCLONE_WIRE_TYPE(EdgeRequest);
PLACEGRAPH_CYCLONE_WIRE_TYPE(EdgeReply);

#undef PLACEGRAPH_CYCLONE_WIRE_TYPE

template <typename Core>
using WireOf = typename WireType<Core>::Wire;

template <typename Core>
const dds_topic_descriptor_t* DescriptorOf() {
  return WireType<Core>::Descriptor();
}

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_TYPES_H_
