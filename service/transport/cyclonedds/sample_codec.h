// One sample's bytes as a Cyclone DDS reader receives them (encapsulation header, then CDR), to and
// from its core message: Cyclone's own normalize (the check of every received sample) and stream
// read with idlc's type, then the field copies. For the fuzz targets (tests/fuzz/) and their seed
// corpora; no DDS entity is created.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SAMPLE_CODEC_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SAMPLE_CODEC_H_

#include <cstddef>
#include <string>
#include <string_view>

#include "service/core/status.h"
#include "service/transport/message_dispatch.h"

namespace placegraph::transport::cyclonedds {

// Decodes `bytes` as the WireMessage alternative `wire_index` the way a reader does. Errors:
// kInvalidArgument when the encapsulation is not plain CDR (XCDR1 or XCDR2, either byte order)
// or Cyclone refuses the CDR (malformed, a string or sequence over its bound, an enum outside
// its list: what a reader drops, logging only).
Result<WireMessage> DecodeSample(size_t wire_index, std::string_view bytes);

// The bytes a writer of this adapter sends for `message` (XCDR1, native byte order).
std::string EncodeSample(const WireMessage& message);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_SAMPLE_CODEC_H_
