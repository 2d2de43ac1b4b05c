// placegraph-fuzz-snapshot: random bytes into the snapshot importer's decoder (DecodeSnapshot:
// protobuf, then CheckSnapshot), which `placegraph import` sends to the daemon. What it accepts
// must encode and decode again to the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "service/snapshot/snapshot_check.h"
#include "service/snapshot/snapshot_codec.h"
#include "tests/fuzz/fuzz_expect.h"
#include "tests/fuzz/quiet_protobuf.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  placegraph::fuzz::QuietProtobuf();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using placegraph::fuzz::Expect;
  namespace snapshot = placegraph::snapshot;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto decoded = snapshot::DecodeSnapshot(bytes);
  if (!decoded.ok()) {
    Expect(!decoded.status().message().empty(), "a refused snapshot says why");
    return 0;
  }
  Expect(snapshot::CheckSnapshot(*decoded).ok(), "a decoded snapshot is one map");
  const std::string once = snapshot::EncodeSnapshot(*decoded);
  auto again = snapshot::DecodeSnapshot(once);
  Expect(again.ok(), "an accepted snapshot, encoded again, decodes");
  Expect(snapshot::EncodeSnapshot(*again) == once, "encoding an accepted snapshot is stable");
  return 0;
}
