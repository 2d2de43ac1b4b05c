// Counters behind `placegraph status`: accepted keyframes, ingest rate, rejects by reason.
// IngestPipeline records into it; the status query reads a snapshot. Thread-safe.
#ifndef PLACEGRAPH_SERVICE_INGEST_INGEST_STATISTICS_H_
#define PLACEGRAPH_SERVICE_INGEST_INGEST_STATISTICS_H_

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "service/core/queries.h"
#include "service/core/service_messages.h"

namespace placegraph::ingest {

class IngestStatistics {
 public:
  // Rate window: accepted keyframes per second averaged over this many seconds.
  static constexpr int kRateWindowSeconds = 10;
  // (map, robot) pairs with counters. A robot sending ever new ids must not grow them without
  // bound: a new pair beyond this replaces the least recently seen one that never had a keyframe
  // accepted (else the least recently seen). The totals still count everything.
  static constexpr size_t kMaxTrackedRobots = 4096;

  void RecordAccepted(const std::string& map_id, const std::string& robot_id, int64_t now_ns);
  void RecordRejected(const std::string& map_id, const std::string& robot_id,
                      core::RejectReason reason, int64_t now_ns);
  // Writers with undecodable counts: a new one beyond this replaces the least recently seen.
  static constexpr size_t kMaxTrackedWriters = 1024;
  void RecordUndecodable(const core::UndecodableSample& sample, int64_t now_ns);

  // Per-robot figures (stored counts are filled in by the caller), reject counts, totals.
  struct Snapshot {
    std::vector<core::RobotStatus> robots;
    std::vector<core::RejectCount> reject_counts;
    uint64_t keyframes_total = 0;
    uint64_t rejects_total = 0;
    std::vector<core::UndecodableCount> undecodable;  // most recently seen writer first
    uint64_t undecodable_total = 0;
  };
  Snapshot TakeSnapshot(int64_t now_ns) const;

 private:
  struct RobotCounters {
    uint64_t accepted = 0;
    uint64_t rejected = 0;
    int64_t last_seen_ns = 0;
    std::array<uint64_t, core::kRejectReasonCount> by_reason{};
    // Accepted keyframes per whole second, ring indexed by second % window.
    std::array<std::pair<int64_t, uint32_t>, kRateWindowSeconds> per_second{};
  };
  RobotCounters& CountersLocked(const std::string& map_id, const std::string& robot_id);

  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, RobotCounters> robots_;  // (map, robot)
  uint64_t keyframes_total_ = 0;
  uint64_t rejects_total_ = 0;
  struct WriterCounters {
    core::UndecodableCount count;
    int64_t last_seen_ns = 0;
  };
  std::map<std::string, WriterCounters> writers_;  // by writer GUID
  uint64_t undecodable_total_ = 0;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_INGEST_STATISTICS_H_
