// The robots of a fault scenario: one placegraph::Client participant per robot, each publishing
// its keyframes (and a detection set with each) at a fixed rate on its own thread, retrying a
// write the transport refused, as a robot keeps its samples until they are taken.
#ifndef PLACEGRAPH_BENCH_FAULTS_ROBOT_FLEET_H_
#define PLACEGRAPH_BENCH_FAULTS_ROBOT_FLEET_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/ingest/sample_set.h"
#include "client/client.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct RobotFleetOptions {
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain_id = 0;
  std::string map_id;
  std::string robot_prefix = "robot";  // robots are <prefix>-1 .. <prefix>-N
  int robots = 20;
  int keyframes_per_robot = 1000;      // the most each robot publishes
  double rate_hz = 5;                  // keyframes per second per robot
};

struct RobotProgress {
  std::string robot_id;
  uint64_t sent = 0;            // keyframes the transport took
  uint64_t acked = 0;           // the highest id the daemon acknowledged
  uint64_t write_failures = 0;  // writes refused (a full or blocked history) and retried
  double longest_write_ms = 0;  // the longest one keyframe's writes (with retries) held the robot
};

class RobotFleet {
 public:
  // Makes every robot's samples and participant. Errors: the client's.
  static Result<std::unique_ptr<RobotFleet>> Create(const RobotFleetOptions& options);
  ~RobotFleet();

  // Starts each robot's publishing thread (once).
  void Start();
  // Stops publishing after the keyframe each robot is writing and waits for that write (the
  // history stays). Not from a publishing thread.
  void StopPublishing();
  // Every robot's counters now.
  std::vector<RobotProgress> Progress() const;
  uint64_t TotalSent() const;
  uint64_t TotalAcked() const;
  // True once every robot's published keyframes are acknowledged, waiting up to `timeout`.
  bool WaitForAcks(std::chrono::milliseconds timeout);
  // From now on FirstAckSince() reports how long after this call the first ack of any robot came.
  void MarkRestart();
  // Milliseconds from the last MarkRestart to the first ack after it; negative while none came.
  double FirstAckSinceMs() const;

 private:
  explicit RobotFleet(RobotFleetOptions options) : options_(std::move(options)) {}
  void Publish(size_t robot);
  void OnAck();

  struct Robot {
    RobotSamples samples;
    std::unique_ptr<Client> client;
    std::atomic<uint64_t> sent{0};
    std::atomic<uint64_t> write_failures{0};
    std::atomic<int64_t> longest_write_ns{0};
  };
  RobotFleetOptions options_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> restart_ns_{0};    // steady clock of the last MarkRestart
  std::atomic<int64_t> first_ack_ns_{0};  // steady clock of the first ack after it; 0: none yet
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_ROBOT_FLEET_H_
