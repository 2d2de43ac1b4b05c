// A `placegraph ... --json` listing once it has stopped changing: the mapping worker maps after
// each commit, so an acknowledged run is not yet a final map. Integration tests of the junction
// layer and its edge objects poll with it.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_SETTLED_LISTING_H_
#define PLACEGRAPH_TESTS_INTEGRATION_SETTLED_LISTING_H_

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {

// `args` (with --json) printed the same for two seconds; nullopt on a failed command or after 60 s.
inline std::optional<JsonValue> SettledListing(DaemonProcess& daemon, const std::vector<std::string>& args) {
  std::optional<JsonValue> last;
  std::string last_text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto stable_since = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    const process::RunResult r = daemon.Cli(args);
    if (r.exit_code != 0) {
      std::fprintf(stderr, "SettledListing: `placegraph %s` exited %d:\n%s%s\n", args.front().c_str(), r.exit_code,
                   r.out.c_str(), r.err.c_str());
      return std::nullopt;
    }
    if (r.out != last_text) {
      last_text = r.out;
      last = JsonValue::Parse(r.out);
      stable_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - stable_since > std::chrono::seconds(2)) {
      return last;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  return std::nullopt;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_SETTLED_LISTING_H_
