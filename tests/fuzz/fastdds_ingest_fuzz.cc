// placegraph-fuzz-fastdds-ingest: random bytes through Fast DDS's type support for each ingest
// type (fastddsgen's deserializer, the adapter's own id reading and field copies), then validation.
#include "service/transport/fastdds/sample_codec.h"
#include "tests/fuzz/ingest_cdr_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fastdds = placegraph::transport::fastdds;
  return placegraph::fuzz::FuzzIngestSample(data, size, fastdds::DecodeSample, fastdds::EncodeSample);
}
