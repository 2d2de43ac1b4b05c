#include "tests/testing/daemon_process.h"

#include <signal.h>

#include <thread>

#include <gtest/gtest.h>

namespace placegraph::testing {

DaemonProcess::DaemonProcess(std::string dir, int domain, std::vector<std::string> extra_args)
    : dir_(std::move(dir)), db_path_(dir_ + "/map.db"), domain_(domain),
      extra_args_(std::move(extra_args)) {}

DaemonProcess::~DaemonProcess() {
  if (process_ && process_->Running()) Stop(std::chrono::seconds(10));
}

bool DaemonProcess::Start(std::chrono::milliseconds timeout) {
  std::vector<std::string> argv = {process::BinaryPath("service/daemon/placegraphd"), "--db", db_path_,
                                   "--domain", std::to_string(domain_), "--loopback-only"};
  argv.insert(argv.end(), extra_args_.begin(), extra_args_.end());
  process_ = std::make_unique<process::ChildProcess>(argv, dir_ + "/placegraphd-" + std::to_string(++starts_));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!process_->Running()) {
      ADD_FAILURE() << "placegraphd exited early:\n" << Log();
      return false;
    }
    process::RunResult r = Cli({"status", "--timeout", "1000"});
    if (r.exit_code == 0) return true;
  }
  ADD_FAILURE() << "placegraphd did not answer within the timeout:\n" << Log();
  return false;
}

std::optional<int> DaemonProcess::Stop(std::chrono::milliseconds timeout) {
  if (!process_) return std::nullopt;
  process_->Signal(SIGTERM);
  return process_->Wait(timeout);
}

void DaemonProcess::Kill() {
  if (!process_) return;
  process_->Signal(SIGKILL);
  process_->Wait(std::chrono::seconds(5));
}

process::RunResult DaemonProcess::Cli(std::vector<std::string> args, std::chrono::milliseconds timeout) {
  std::vector<std::string> argv = {process::BinaryPath("client/cli/placegraph")};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--domain");
  argv.push_back(std::to_string(domain_));
  if (!cli_vendor_.empty()) {
    argv.push_back("--dds");
    argv.push_back(cli_vendor_);
  }
  if (!cli_security_.empty()) {
    argv.push_back("--security");
    argv.push_back(cli_security_);
  }
  return process::Run(argv, dir_ + "/cli-" + std::to_string(++cli_runs_), timeout);
}

std::optional<JsonValue> DaemonProcess::CliJson(std::vector<std::string> args) {
  args.push_back("--json");
  process::RunResult r = Cli(args);
  if (r.exit_code != 0) {
    ADD_FAILURE() << "placegraph exited " << r.exit_code << ": " << r.err;
    return std::nullopt;
  }
  auto parsed = JsonValue::Parse(r.out);
  if (!parsed) ADD_FAILURE() << "placegraph --json printed no JSON: " << r.out;
  return parsed;
}

std::string DaemonProcess::Log() const { return process_ ? process_->Stderr() : std::string(); }

}  // namespace placegraph::testing
