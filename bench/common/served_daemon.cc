#include "bench/common/served_daemon.h"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace placegraph::bench {

ServedDaemon::~ServedDaemon() {
  client.reset();
  if (process) {
    process->Signal(SIGTERM);
    process->Wait(std::chrono::seconds(20));
  }
}

Result<std::unique_ptr<ServedDaemon>> StartServedDaemon(const std::string& daemon, const std::string& db, int domain,
                                                       transport::Vendor vendor, const std::vector<std::string>& extra_args,
                                                       const std::string& log_prefix, const std::string& participant_name) {
  std::vector<std::string> argv = {daemon, "--db", db, "--domain", std::to_string(domain), "--dds",
                                   vendor == transport::Vendor::kCycloneDds ? "cyclonedds" : "fastdds",
                                   "--loopback-only", "--log-level", "warning"};
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  auto served = std::make_unique<ServedDaemon>();
  served->process = std::make_unique<process::ChildProcess>(argv, log_prefix);
  ClientOptions options;
  options.vendor = vendor;
  options.domain_id = domain;
  options.require_loopback = true;
  options.request_timeout = std::chrono::seconds(30);
  options.participant_name = participant_name;
  auto client = Client::Create(options);
  if (!client.ok()) return client.status();
  served->client = std::move(*client);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!served->client->GetStatus().ok()) {
    if (!served->process->Running()) return Unavailable("placegraphd exited: " + served->process->Stderr());
    if (std::chrono::steady_clock::now() > deadline) return Timeout("placegraphd did not answer in 30 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return served;
}

std::string BuiltDaemonPath() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return (exe.parent_path() / ".." / ".." / "service" / "daemon" / "placegraphd").lexically_normal().string();
}

}  // namespace placegraph::bench
