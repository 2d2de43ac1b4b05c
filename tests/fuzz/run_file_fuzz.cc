// placegraph-fuzz-run-file: random bytes into the run-file reader (ParseRunFile: protobuf, then
// its consistency checks) that placegraph-eval and the replays import runs with. What it accepts
// must serialize and parse again to the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "client/sim/run_file/run_file.h"
#include "tests/fuzz/fuzz_expect.h"
#include "tests/fuzz/quiet_protobuf.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  placegraph::fuzz::QuietProtobuf();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using placegraph::fuzz::Expect;
  namespace run_file = placegraph::sim::run_file;
  auto run = run_file::ParseRunFile(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!run.ok()) {
    Expect(!run.status().message().empty(), "a refused run file says why");
    return 0;
  }
  const std::string once = run_file::SerializeRunFile(*run);
  auto again = run_file::ParseRunFile(once);
  Expect(again.ok(), "an accepted run file, written again, parses");
  Expect(run_file::SerializeRunFile(*again) == once, "writing an accepted run file is stable");
  return 0;
}
