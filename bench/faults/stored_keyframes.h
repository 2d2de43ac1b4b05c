// What a map file holds, read with SQLite directly (not through the daemon): PRAGMA
// integrity_check and each robot's stored keyframe ids, to check every acknowledged keyframe is
// there exactly once.
#ifndef PLACEGRAPH_BENCH_FAULTS_STORED_KEYFRAMES_H_
#define PLACEGRAPH_BENCH_FAULTS_STORED_KEYFRAMES_H_

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/faults/robot_fleet.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct StoredKeyframes {
  std::string integrity;                                // PRAGMA integrity_check's first row ("ok")
  std::map<std::string, uint64_t> rows;                 // robot -> keyframe rows
  std::map<std::string, std::set<uint64_t>> ids;        // robot -> distinct keyframe ids
};

// Reads `db_path` (the daemon stopped or killed). Errors: kUnavailable when SQLite cannot open it.
Result<StoredKeyframes> ReadStoredKeyframes(const std::string& db_path, const std::string& map_id);

struct StoreCheck {
  uint64_t stored = 0;        // distinct keyframes of the fleet's robots in the file
  uint64_t duplicates = 0;    // rows beyond one per (robot, keyframe id)
  uint64_t acked_lost = 0;    // ids 1..acked of a robot missing from the file
  uint64_t unacked = 0;       // ids the robots sent above their last ack
};

// `progress` against what the file holds.
StoreCheck CheckStore(const StoredKeyframes& stored, const std::vector<RobotProgress>& progress);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_STORED_KEYFRAMES_H_
