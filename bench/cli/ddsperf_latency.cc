#include "bench/cli/ddsperf_latency.h"

#include <regex>
#include <sstream>

#include "bench/common/median.h"
#include "bench/ingest/find_program.h"
#include "client/process/child_process.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

Result<std::vector<LatencyWindow>> MeasureDdsperfWindows(int domain_id, const std::string& work_dir,
                                                         int seconds) {
  const std::string ddsperf = FindProgram("ddsperf");
  if (ddsperf.empty()) return Unavailable("ddsperf not found (install cyclonedds-tools)");
  transport::TransportOptions options;
  options.domain_id = domain_id;
  if (Status guard = transport::CheckLoopbackConfinement(transport::Vendor::kCycloneDds, options);
      !guard.ok()) {
    return guard;
  }
  const std::string domain = std::to_string(domain_id);
  // pong outlives ping by a second so ping's last window still gets answers.
  process::ChildProcess pong({ddsperf, "-i", domain, "-D", std::to_string(seconds + 1), "pong"},
                             work_dir + "/ddsperf-pong");
  process::RunResult ping = process::Run({ddsperf, "-i", domain, "-D", std::to_string(seconds), "ping"},
                                         work_dir + "/ddsperf-ping", std::chrono::seconds(seconds + 10));
  pong.Wait(std::chrono::seconds(5));
  if (ping.exit_code != 0) {
    return Unavailable("ddsperf ping exited " + std::to_string(ping.exit_code) + ": " + ping.err);
  }
  // "... size 12 mean 35.9us min 10.5us 50% 12.5us 90% 16.8us 99% 1045.7us max 6984.7us cnt 14580"
  const std::regex line(R"(mean ([0-9.]+)us .*50% ([0-9.]+)us 90% ([0-9.]+)us 99% ([0-9.]+)us.* cnt (\d+))");
  std::vector<LatencyWindow> windows;
  std::istringstream lines(ping.out);
  std::smatch m;
  for (std::string text; std::getline(lines, text);) {
    if (!std::regex_search(text, m, line)) continue;
    windows.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stoul(m[5])});
  }
  if (windows.empty()) return Unavailable("ddsperf ping reported no round trips: " + ping.out);
  return windows;
}

std::vector<LatencyWindow> WindowsOf(const std::vector<double>& micros, size_t per_window) {
  std::vector<LatencyWindow> windows;
  for (size_t begin = 0; begin + per_window <= micros.size(); begin += per_window) {
    const std::vector<double> part(micros.begin() + begin, micros.begin() + begin + per_window);
    double sum = 0;
    for (double us : part) sum += us;
    windows.push_back({sum / part.size(), Percentile(part, 0.5), Percentile(part, 0.9), Percentile(part, 0.99),
                       part.size()});
  }
  return windows;
}

LatencyWindow MedianWindow(const std::vector<LatencyWindow>& windows) {
  std::vector<double> mean, p50, p90, p99;
  size_t count = 0;
  for (const LatencyWindow& w : windows) {
    mean.push_back(w.mean_us);
    p50.push_back(w.p50_us);
    p90.push_back(w.p90_us);
    p99.push_back(w.p99_us);
    count += w.count;
  }
  if (windows.empty()) return {};
  return {Median(mean), Median(p50), Median(p90), Median(p99), count};
}

}  // namespace placegraph::bench
