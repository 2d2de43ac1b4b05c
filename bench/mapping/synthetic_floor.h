// An endless office floor for the mapping benchmark: a row-major grid of square rooms whose
// walls carry landmarks, and a robot sweeping it at 0.5 m per keyframe, so a map of any size
// (1k or 1M keyframes) is made in memory in seconds.
#ifndef PLACEGRAPH_BENCH_MAPPING_SYNTHETIC_FLOOR_H_
#define PLACEGRAPH_BENCH_MAPPING_SYNTHETIC_FLOOR_H_

#include <cstdint>
#include <string>

#include "service/core/ingest_messages.h"

namespace placegraph::bench {

struct SyntheticFloorOptions {
  double room_size_m = 6.0;          // side of each square room
  int rooms_per_row = 400;           // the floor is 400 rooms wide, rows added as needed
  int landmarks_per_wall = 40;       // landmarks on each of a room's 4 walls
  double step_m = 0.5;               // keyframe spacing (360ST: every 0.5 m)
  int robots = 3;                    // robots sweeping interleaved rows
  int rows = 0;                      // 0: endless; else the floor has this many rows, swept again
                                     // and again (a patrol: every place revisited)
  std::string map_id = "bench-floor";
};

// Produces keyframes in publish order: robot r sweeps rows r, r + robots, ...; each keyframe
// sees its room's wall landmarks (the nearest half of them, as a camera would) and no others.
class SyntheticFloor {
 public:
  explicit SyntheticFloor(SyntheticFloorOptions options) : options_(std::move(options)) {}
  core::Keyframe Next() { return At(produced_++); }
  // The n-th keyframe in publish order (robot n % robots), whatever was produced before.
  core::Keyframe At(uint64_t n) const;
  uint64_t produced() const { return produced_; }
  const SyntheticFloorOptions& options() const { return options_; }

 private:
  SyntheticFloorOptions options_;
  uint64_t produced_ = 0;
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_MAPPING_SYNTHETIC_FLOOR_H_
