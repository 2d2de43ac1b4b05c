// What a CARMEN log becomes when a robot replays it: keyframes at the corrected poses and every
// scan as a core::Scan joined to the keyframe taken with it. placegraph-replay-carmen publishes it.
#ifndef PLACEGRAPH_CLIENT_REPLAY_REPLAY_PLAN_H_
#define PLACEGRAPH_CLIENT_REPLAY_REPLAY_PLAN_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "client/replay/carmen_log.h"
#include "client/replay/laser_geometry.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::replay {

struct ReplayOptions {
  std::string map_id;                // --map: every sample's map
  std::string robot_id = "carmen";   // --robot
  double keyframe_distance_m = 0.5;  // a keyframe once the robot moved this far (0: every scan), as placegraph-sim
  double range_max_m = 0.0;          // --range-max; 0: from the log (laser_geometry.h)
  float return_quality = 100.f;      // quality of a beam with a return (CARMEN logs carry none)
  size_t first_scan = 0;             // --first-scan: scans before it are skipped
  size_t max_scans = 0;              // --max-scans: at most this many scans (0: all)
  int64_t start_stamp_ns = 0;        // stamp of the first scan; later ones keep the log's spacing

  // Names the broken rule: map and robot ids of 1..64 characters, distance and range >= 0,
  // quality in [10, 1000] (the classifier drops beams below 10).
  Status Validate() const;
};

using ReplaySample = std::variant<core::Keyframe, core::Scan>;

struct ReplayPlan {
  std::vector<ReplaySample> samples;  // in publish order: each keyframe right before its scan
  size_t keyframes = 0;
  size_t scans = 0;
  size_t no_return_beams = 0;   // beams at or beyond range_max (sent as range_max, quality 0)
  bool robot_laser = false;     // the scans are the log's ROBOTLASER1 lines (else FLASER)
  size_t beams = 0;             // beams of the first scan
  LaserGeometry geometry;       // of the first scan
};

// Lays the log out for replay. The log's ROBOTLASER1 lines when it has any (they state their
// geometry), else its FLASER lines, whose pose is moved forward by PARAM robot_frontlaser_offset
// for the scan. Scan ids count from 1; a scan taken with a keyframe carries its id, the others 0.
// Stamps follow the log's timestamps from start_stamp_ns, each at least 1 ms after the last (some
// logs print them to 6 digits). A no-return beam reads range_max with quality 0, as the
// simulator's scanner sends it. INVALID_ARGUMENT: options invalid, or no scan to replay.
Result<ReplayPlan> PlanReplay(const CarmenLog& log, const ReplayOptions& options);

}  // namespace placegraph::replay

#endif  // PLACEGRAPH_CLIENT_REPLAY_REPLAY_PLAN_H_
