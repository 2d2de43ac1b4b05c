#include "service/transport/fastdds/sample_codec.h"

#include <cstring>

#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/received_sample.h"

namespace placegraph::transport::fastdds {

using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

Result<WireMessage> DecodeSample(size_t wire_index, std::string_view bytes) {
  return ForWireType(wire_index, [&](auto type) -> Result<WireMessage> {
    using Core = typename decltype(type)::type;
    Payload payload(static_cast<uint32_t>(bytes.size()));
    if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
    payload.length = static_cast<uint32_t>(bytes.size());
    ReceivedPubSubType<Core> type_support;
    Received<Core> sample;
    type_support.deserialize(&payload, &sample);
    if (!sample.fault.empty()) return InvalidArgument(sample.fault);
    Core core;
    CopyFromWire(sample.wire, core);
    RestoreIds(sample.ids, core);
    return WireMessage(std::in_place_type<Core>, std::move(core));
  });
}

std::string EncodeSample(const WireMessage& message) {
  return std::visit(
      [](const auto& core) {
        using Core = std::decay_t<decltype(core)>;
        ReceivedPubSubType<Core> type_support;
        Received<Core> sample;
        CopyToWire(core, Correlation{}, sample.wire);
        Payload payload(type_support.getSerializedSizeProvider(&sample)());
        if (!type_support.serialize(&sample, &payload)) return std::string();
        return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
      },
      message);
}

}  // namespace placegraph::transport::fastdds
