// A real placegraphd on a temporary database and the test's own DDS domain, plus the real CLI.
// Integration tests start one per test and stop (or kill) it as a user would.
#ifndef PLACEGRAPH_TESTS_TESTING_DAEMON_PROCESS_H_
#define PLACEGRAPH_TESTS_TESTING_DAEMON_PROCESS_H_

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "client/process/child_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {

class DaemonProcess {
 public:
  // `dir` holds the database (map.db) and the logs; `domain` the DDS domain.
  DaemonProcess(std::string dir, int domain, std::vector<std::string> extra_args = {});
  ~DaemonProcess();

  // Starts placegraphd and waits until `placegraph status` answers. False with the log on failure.
  bool Start(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  // SIGTERM and wait for the exit code.
  std::optional<int> Stop(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  // SIGKILL, no chance to drain.
  void Kill();

  // Every later Cli() (and Start()'s readiness check) adds `--dds vendor` ("fastdds" or
  // "cyclonedds"); without it the CLI uses its default. Start the daemon on a vendor with
  // extra_args {"--dds", vendor}: the two are independent, so a test can mix vendors.
  void SetCliVendor(std::string vendor) { cli_vendor_ = std::move(vendor); }
  // Every later Cli() adds `--security dir` (an identity directory; DDS Security tests).
  void SetCliSecurity(std::string dir) { cli_security_ = std::move(dir); }

  // Runs `placegraph <args> --domain D` and returns what it printed and its exit code.
  process::RunResult Cli(std::vector<std::string> args, std::chrono::milliseconds timeout = std::chrono::seconds(20));
  // The same with --json, parsed; nullopt (and a test failure) when it failed or is not JSON.
  std::optional<JsonValue> CliJson(std::vector<std::string> args);

  const std::string& db_path() const { return db_path_; }
  int domain() const { return domain_; }
  std::string Log() const;  // placegraphd's stderr of the latest start

 private:
  std::string dir_;
  std::string db_path_;
  int domain_;
  std::vector<std::string> extra_args_;
  std::string cli_vendor_;  // empty: the CLI's default
  std::string cli_security_;  // empty: no --security
  std::unique_ptr<process::ChildProcess> process_;
  int starts_ = 0;
  int cli_runs_ = 0;
};

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_TESTING_DAEMON_PROCESS_H_
