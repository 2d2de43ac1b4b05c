// `placegraph places` of a map once it has stopped changing: the mapping worker maps after each
// commit, so integration tests that publish a fleet wait for this before asking about the map.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_SETTLED_PLACES_H_
#define PLACEGRAPH_TESTS_INTEGRATION_SETTLED_PLACES_H_

#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {

// The listing once it has not changed for two seconds; nullopt after 60 s or on a CLI failure.
inline std::optional<JsonValue> SettledPlaces(DaemonProcess& daemon, const std::string& map) {
  std::string last;
  auto stable_since = std::chrono::steady_clock::now();
  const auto deadline = stable_since + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    const process::RunResult r = daemon.Cli({"places", "--map", map, "--json"});
    if (r.exit_code != 0) return std::nullopt;
    if (r.out != last) {
      last = r.out;
      stable_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - stable_since > std::chrono::seconds(2)) {
      return JsonValue::Parse(r.out);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  return std::nullopt;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_SETTLED_PLACES_H_
