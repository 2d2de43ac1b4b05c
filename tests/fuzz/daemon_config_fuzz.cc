// placegraph-fuzz-daemon-config: random text as placegraphd's --config file (ParseConfigText,
// every key of the option table, then Validate). Options it accepts, printed as --print-config
// prints them, must read back as the same options (daemon_options.h: a pure function), and
// hold no infinite or NaN number.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <string_view>

#include "service/daemon/daemon_options.h"
#include "service/options/config_file.h"
#include "tests/fuzz/fuzz_expect.h"

namespace placegraph::fuzz {
namespace {

Result<daemon::DaemonOptions> ReadConfig(std::string_view text) {
  auto settings = options::ParseConfigText(text, "fuzz.conf");
  if (!settings.ok()) return settings.status();
  daemon::DaemonOptions read;
  if (Status s = daemon::ApplyConfigSettings(*settings, read); !s.ok()) return s;
  if (Status s = read.Validate(); !s.ok()) return s;
  return read;
}

// What --print-config prints.
std::string Printed(const daemon::DaemonOptions& options) {
  return options::FormatConfig(daemon::DescribeDaemonOptions(options));
}

}  // namespace
}  // namespace placegraph::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace placegraph::fuzz;
  auto read = ReadConfig(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!read.ok()) {
    Expect(!read.status().message().empty(), "a refused config file says why");
    return 0;
  }
  // No rule of the daemon's is served by an infinite or undefined number.
  for (const auto& option : placegraph::daemon::DaemonOptionTable()) {
    if (option.kind != placegraph::options::ValueKind::kReal) continue;
    const double value = std::strtod(option.print(*read).c_str(), nullptr);
    Expect(std::isfinite(value), "an accepted option holds a finite number");
  }
  const std::string printed = Printed(*read);
  auto again = ReadConfig(printed);
  Expect(again.ok(), "printed options read back");
  Expect(Printed(*again) == printed, "printed options read back as the same options");
  return 0;
}
