// One sample's bytes as a Fast DDS reader receives them (encapsulation header, then CDR), to and
// from its core message, through the same type support the Participant's readers use. For the fuzz
// targets (tests/fuzz/) and their seed corpora; no DDS entity is created.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_CODEC_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_CODEC_H_

#include <cstddef>
#include <string>
#include <string_view>

#include "service/core/status.h"
#include "service/transport/message_dispatch.h"

namespace placegraph::transport::fastdds {

// Decodes `bytes` as the WireMessage alternative `wire_index` the way a reader does: the ids as
// sent, then fastddsgen's deserializer, then the field copies. Errors: kInvalidArgument with the
// fault a reader reports as undecodable ("malformed CDR", "string without its closing NUL", ...).
Result<WireMessage> DecodeSample(size_t wire_index, std::string_view bytes);

// The bytes a writer of this adapter sends for `message` (little-endian CDR).
std::string EncodeSample(const WireMessage& message);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_CODEC_H_
