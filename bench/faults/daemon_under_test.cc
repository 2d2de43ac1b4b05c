#include "bench/faults/daemon_under_test.h"

#include <signal.h>

#include <cstdio>

namespace placegraph::bench {
namespace {

// VmRSS of `pid` in MiB; 0 when /proc cannot tell (it exited).
double ResidentMib(pid_t pid) {
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/status").c_str(), "r");
  if (f == nullptr) return 0;
  char line[256];
  double kib = 0;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::sscanf(line, "VmRSS: %lf kB", &kib) == 1) break;
  }
  std::fclose(f);
  return kib / 1024;
}

}  // namespace

DaemonUnderTest::DaemonUnderTest(std::string daemon_path, std::string work_dir, transport::Vendor vendor, int domain)
    : daemon_path_(std::move(daemon_path)),
      work_dir_(std::move(work_dir)),
      db_path_(work_dir_ + "/map.db"),
      vendor_(vendor),
      domain_(domain) {}

DaemonUnderTest::~DaemonUnderTest() {
  stop_sampling_ = true;
  if (sampler_.joinable()) sampler_.join();
  control_.reset();
  if (process_ && process_->Running()) Stop();
}

Status DaemonUnderTest::Launch() {
  if (!control_) {
    ClientOptions options;
    options.vendor = vendor_;
    options.domain_id = domain_;
    options.request_timeout = std::chrono::milliseconds(1000);
    options.participant_name = "faults-control";
    auto client = Client::Create(options);
    if (!client.ok()) return client.status();
    control_ = std::move(client).value();
    first_start_ = std::chrono::steady_clock::now();
    sampler_ = std::thread([this] { SampleRss(); });
  }
  process_ = std::make_unique<process::ChildProcess>(
      std::vector<std::string>{daemon_path_, "--db", db_path_, "--domain", std::to_string(domain_), "--dds",
                               vendor_ == transport::Vendor::kCycloneDds ? "cyclonedds" : "fastdds",
                               "--auto-create-maps", "--loopback-only", "--log-level", "warning"},
      work_dir_ + "/placegraphd-" + std::to_string(++starts_));
  pid_ = process_->pid();
  return Status::Ok();
}

Status DaemonUnderTest::Start() {
  if (Status s = Launch(); !s.ok()) return s;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!control_->GetStatus().ok()) {
    if (!process_->Running()) return Unavailable("placegraphd exited: " + process_->Stderr());
    if (std::chrono::steady_clock::now() > deadline) return Timeout("placegraphd did not answer in 60 s");
  }
  return Status::Ok();
}

void DaemonUnderTest::Kill() {
  if (!process_) return;
  pid_ = -1;
  process_->Signal(SIGKILL);
  process_->Wait(std::chrono::seconds(10));
}

std::optional<int> DaemonUnderTest::Stop() {
  if (!process_) return std::nullopt;
  process_->Signal(SIGTERM);
  std::optional<int> code = process_->Wait(std::chrono::seconds(30));
  pid_ = -1;
  return code;
}

Status DaemonUnderTest::CreateMap(const std::string& map_id) {
  auto created = control_->CreateMap(map_id);
  return created.ok() ? Status::Ok() : created.status();
}

void DaemonUnderTest::SampleRss() {
  while (!stop_sampling_) {
    const pid_t pid = pid_;
    if (pid > 0) {
      const double mib = ResidentMib(pid);
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - first_start_).count();
      if (mib > 0) {
        std::lock_guard<std::mutex> lock(rss_mutex_);
        rss_.push_back({t, mib});
      }
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
}

std::vector<RssSample> DaemonUnderTest::RssSamples() const {
  std::lock_guard<std::mutex> lock(rss_mutex_);
  return rss_;
}

std::string DaemonUnderTest::LastStderr() const { return process_ ? process_->Stderr() : std::string(); }

}  // namespace placegraph::bench
