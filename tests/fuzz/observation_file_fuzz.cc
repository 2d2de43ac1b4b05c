// placegraph-fuzz-observation-file: random text as a CLI observation file (ParseObservation:
// the JSON reader, then the fields). What it accepts must format and parse again to the same file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "client/cli/observation_file.h"
#include "tests/fuzz/fuzz_expect.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using placegraph::fuzz::Expect;
  namespace cli = placegraph::cli;
  auto request = cli::ParseObservation(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!request.ok()) {
    Expect(!request.status().message().empty(), "a refused observation file says why");
    return 0;
  }
  const std::string once = cli::FormatObservation(*request);
  auto again = cli::ParseObservation(once);
  Expect(again.ok(), "an accepted observation, formatted, parses");
  Expect(cli::FormatObservation(*again) == once, "formatting an accepted observation is stable");
  return 0;
}
