// The placegraphd a fault scenario runs on one database: started, killed with SIGKILL, restarted
// and stopped as an operator (or a crash) would, with its resident memory sampled every second.
#ifndef PLACEGRAPH_BENCH_FAULTS_DAEMON_UNDER_TEST_H_
#define PLACEGRAPH_BENCH_FAULTS_DAEMON_UNDER_TEST_H_

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "client/process/child_process.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct RssSample {
  double t_s = 0;     // since the daemon's first start
  double mib = 0;     // VmRSS of placegraphd
};

class DaemonUnderTest {
 public:
  // `work_dir` holds map.db and the logs (placegraphd-N.out/.err, one pair per start).
  DaemonUnderTest(std::string daemon_path, std::string work_dir, transport::Vendor vendor, int domain);
  ~DaemonUnderTest();

  // Starts placegraphd; returns at once (the robots' acks tell when it serves).
  Status Launch();
  // Starts placegraphd and waits until a status query answers (up to 60 s). Errors: its stderr.
  Status Start();
  // SIGKILL and reap: no commit, no goodbye.
  void Kill();
  // SIGTERM; its exit code, nullopt when it did not exit within 30 s.
  std::optional<int> Stop();
  // Creates the scenario's map through the status client.
  Status CreateMap(const std::string& map_id);

  const std::string& db_path() const { return db_path_; }
  std::vector<RssSample> RssSamples() const;
  std::string LastStderr() const;

 private:
  void SampleRss();

  std::string daemon_path_, work_dir_, db_path_;
  transport::Vendor vendor_;
  int domain_;
  int starts_ = 0;
  std::unique_ptr<process::ChildProcess> process_;
  std::unique_ptr<Client> control_;  // status queries and map creation
  std::atomic<pid_t> pid_{-1};       // the running placegraphd, -1 while none
  std::atomic<bool> stop_sampling_{false};
  std::chrono::steady_clock::time_point first_start_;
  mutable std::mutex rss_mutex_;
  std::vector<RssSample> rss_;
  std::thread sampler_;
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_DAEMON_UNDER_TEST_H_
