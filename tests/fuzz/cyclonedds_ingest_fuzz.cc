// placegraph-fuzz-cyclonedds-ingest: random bytes through Cyclone DDS's type support for each
// ingest type (its normalize and stream read with idlc's ops, the adapter's field copies), then
// validation.
#include "service/transport/cyclonedds/sample_codec.h"
#include "tests/fuzz/ingest_cdr_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace cyclonedds = placegraph::transport::cyclonedds;
  return placegraph::fuzz::FuzzIngestSample(data, size, cyclonedds::DecodeSample,
                                            cyclonedds::EncodeSample);
}
