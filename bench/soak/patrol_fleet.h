// The robots of the soak: one placegraph::Client participant each, patrolling the synthetic
// floor's rows at a fixed rate and sending a keyframe, its detection set and its scan each tick.
#ifndef PLACEGRAPH_BENCH_SOAK_PATROL_FLEET_H_
#define PLACEGRAPH_BENCH_SOAK_PATROL_FLEET_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench/mapping/synthetic_floor.h"
#include "client/client.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct PatrolFleetOptions {
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain_id = 0;
  std::string map_id = "soak";
  int robots = 32;
  double rate_hz = 10;     // keyframes (each with its detections and scan) per second per robot
  int rows = 8;            // the building: rows of rooms, patrolled again and again
  int rooms_per_row = 25;  // 6 m rooms: a row takes a robot 30 s at 10 Hz and 0.5 m a keyframe
};

class PatrolFleet {
 public:
  // Makes every robot's participant. Errors: the client's.
  static Result<std::unique_ptr<PatrolFleet>> Create(const PatrolFleetOptions& options);
  ~PatrolFleet();  // Stop()s

  // Waits until each robot's keyframe, detection and scan writers have found the daemon's readers.
  // Errors: kTimeout.
  Status WaitForDaemon(std::chrono::milliseconds timeout);
  // Starts each robot's thread (once).
  void Start();
  // Stops after the tick each robot is sending and waits for it.
  void Stop();
  uint64_t KeyframesSent() const;
  uint64_t KeyframesAcked() const;
  uint64_t Rejects() const { return rejects_; }
  // Per reason, how many rejects and one's message ("overloaded 12 (queue full)", ...).
  std::string RejectSummary() const;
  // Writes the transport refused (a full or blocked history), each retried.
  uint64_t WriteRetries() const { return retries_; }

 private:
  explicit PatrolFleet(PatrolFleetOptions options);
  void Patrol(size_t robot);
  void OnReject(const core::Reject& reject);
  // Robot `robot`'s keyframe `k` (from 0) and what it sends with it.
  core::Keyframe KeyframeOf(size_t robot, uint64_t k, int64_t stamp_ns) const;
  // Sends `send` until the transport takes it or Stop; false when stopped first.
  template <typename Send>
  bool Retried(Send&& send);

  struct Robot {
    std::string id;
    std::unique_ptr<Client> client;
    std::atomic<uint64_t> sent{0};
  };
  PatrolFleetOptions options_;
  SyntheticFloor floor_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> rejects_{0};
  mutable std::mutex reject_mutex_;
  std::map<std::string, std::pair<uint64_t, std::string>> rejects_by_reason_;  // count, a message
  std::atomic<uint64_t> retries_{0};
};

// The detection set a robot of the synthetic floor sends with `keyframe`: a few objects of its room.
core::DetectionSet RoomDetections(const core::Keyframe& keyframe, double room_size_m);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_SOAK_PATROL_FLEET_H_
