// The body of placegraph-fuzz-fastdds-ingest and placegraph-fuzz-cyclonedds-ingest: the first
// byte picks an ingest topic (kIngestTopics), the rest is one received sample for the vendor's DecodeSample.
#ifndef PLACEGRAPH_TESTS_FUZZ_INGEST_CDR_FUZZ_H_
#define PLACEGRAPH_TESTS_FUZZ_INGEST_CDR_FUZZ_H_

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>

#include "service/core/status.h"
#include "service/transport/message_dispatch.h"
#include "tests/fuzz/accepted_sample.h"
#include "tests/fuzz/fuzz_expect.h"

namespace placegraph::fuzz {

// The robot topics, in Topic order; the input's first byte modulo their count picks one.
inline constexpr transport::Topic kIngestTopics[] = {
    transport::Topic::kKeyframes,    transport::Topic::kDetections, transport::Topic::kScans,
    transport::Topic::kLoopClosures, transport::Topic::kEdgeStates, transport::Topic::kCategoryVectors};

// Decode is the vendor's DecodeSample; Encode its EncodeSample. A sample that decodes goes on as
// the daemon takes it, and must survive one more trip through the same vendor unchanged.
template <typename Decode, typename Encode>
int FuzzIngestSample(const uint8_t* data, size_t size, Decode decode, Encode encode) {
  if (size == 0) return 0;
  const size_t wire_index = transport::WireIndexOf(kIngestTopics[data[0] % std::size(kIngestTopics)]);
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  Result<transport::WireMessage> decoded = decode(wire_index, bytes);
  if (!decoded.ok()) {
    Expect(!decoded.status().message().empty(), "an undecodable sample says why");
    return 0;
  }
  Expect(decoded->index() == wire_index, "a sample decodes as the type of its topic");
  CheckReceivedSample(*decoded);
  // Re-encoding what was decoded gives bytes that decode to the same encoding again.
  const std::string once = encode(*decoded);
  Result<transport::WireMessage> again = decode(wire_index, once);
  Expect(again.ok(), "a decoded sample, encoded again, decodes");
  Expect(encode(*again) == once, "decode and encode agree");
  return 0;
}

}  // namespace placegraph::fuzz

#endif  // PLACEGRAPH_TESTS_FUZZ_INGEST_CDR_FUZZ_H_
