#include "bench/ingest/round_trip_floor.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "bench/cli/ddsperf_latency.h"
#include "bench/ingest/vendor_name.h"
#include "client/process/child_process.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

// The options of a round-trip participant: `identity` of `security_dir` when one is given.
Result<transport::TransportOptions> RoundTripOptions(int domain_id, const std::string& name,
                                                     const std::string& security_dir,
                                                     const std::string& identity) {
  transport::TransportOptions options;
  options.domain_id = domain_id;
  options.participant_name = name;
  if (!security_dir.empty()) {
    auto security = transport::LoadSecurityDirectory(security_dir + "/" + identity);
    if (!security.ok()) return security.status();
    options.security = std::move(*security);
  }
  return options;
}

int RunRoundTripServer(transport::Vendor vendor, int domain_id, const std::string& security_dir) {
  // Blocked before the transport starts its threads, so they inherit the mask and only sigwait
  // below takes SIGTERM.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  auto options = RoundTripOptions(domain_id, "bench-rtt-server", security_dir, "daemon");
  if (!options.ok()) {
    std::fprintf(stderr, "rtt server: %s\n", options.status().ToString().c_str());
    return 1;
  }
  auto server = transport::CreateTransport(vendor, *options);
  Status s = server.ok() ? (*server)->Serve(transport::Service::kMapQuery,
                                            [](const transport::Request&) {
                                              return transport::Reply(core::MapQueryReply{});
                                            })
                         : server.status();
  if (!s.ok()) {
    std::fprintf(stderr, "rtt server: %s\n", s.ToString().c_str());
    return 1;
  }
  int signal_number = 0;
  sigwait(&stop, &signal_number);
  return 0;
}

Result<RoundTripFigures> MeasureTransportRoundTrip(const ChildRoleOptions& options,
                                                   std::chrono::milliseconds duration) {
  auto transport_options =
      RoundTripOptions(options.domain_id, "bench-rtt-client", options.security_dir, "operator");
  if (!transport_options.ok()) return transport_options.status();
  process::ChildProcess server({options.self_path, "--role", "rtt-server", "--dds",
                                VendorName(options.vendor), "--domain",
                                std::to_string(options.domain_id), "--security",
                                options.security_dir},
                               options.work_dir + "/rtt-server-" + VendorName(options.vendor) +
                                   (options.security_dir.empty() ? "" : "-secure"));
  auto client = transport::CreateTransport(options.vendor, *transport_options);
  if (!client.ok()) return client.status();
  const transport::Request request = core::MapQueryRequest{};
  // The first call waits for discovery and may be re-sent; it is not a round trip of interest.
  if (auto first = (*client)->Call(request, std::chrono::seconds(10)); !first.ok()) {
    return Status(first.status().code(), "round-trip floor: " + first.status().message() +
                                             " (server: " + server.Stderr() + ")");
  }
  std::vector<double> micros;
  const auto end = Clock::now() + duration;
  while (Clock::now() < end) {
    const auto start = Clock::now();
    auto reply = (*client)->Call(request, std::chrono::seconds(2));
    if (!reply.ok()) return reply.status();
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  server.Signal(SIGTERM);
  server.Wait(std::chrono::seconds(5));
  RoundTripFigures figures;
  figures.round_trips = micros.size();
  figures.mean_us = std::accumulate(micros.begin(), micros.end(), 0.0) / micros.size();
  std::nth_element(micros.begin(), micros.begin() + micros.size() / 2, micros.end());
  figures.median_us = micros[micros.size() / 2];
  return figures;
}

Result<RoundTripFigures> MeasureDdsperfRoundTrip(int domain_id, const std::string& work_dir,
                                                 int seconds) {
  auto windows = MeasureDdsperfWindows(domain_id, work_dir, seconds);
  if (!windows.ok()) return windows.status();
  RoundTripFigures figures;
  figures.mean_us = windows->back().mean_us;
  figures.median_us = windows->back().p50_us;
  for (const LatencyWindow& window : *windows) figures.round_trips += window.count;
  return figures;
}

}  // namespace placegraph::bench
