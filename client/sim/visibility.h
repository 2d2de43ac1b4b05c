// Which landmarks a robot sees from a position: in range, any bearing (a 360° camera),
// with a clear line of sight. The robot simulator asks it once per keyframe.
#ifndef PLACEGRAPH_CLIENT_SIM_VISIBILITY_H_
#define PLACEGRAPH_CLIENT_SIM_VISIBILITY_H_

#include <cstdint>
#include <vector>

#include "client/sim/landmarks.h"
#include "client/sim/occupancy_grid.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct VisibilityOptions {
  double max_range_m = 8.0;    // landmarks further than this from the robot are not seen
  double bucket_size_m = 2.0;  // side of the spatial buckets that pick candidates in range

  // Names the broken rule: max_range_m > 0, bucket_size_m > 0.
  Status Validate() const;
};

// True when every cell of the Bresenham line from `from` to `to` (both included) is free.
// The landmark index and the object detector share this sight rule.
bool LineOfSight(const OccupancyGrid& grid, CellIndex from, CellIndex to);

class VisibilityIndex {
 public:
  // Keeps references to `grid` and `landmarks`: both must outlive the index. Options must be valid.
  VisibilityIndex(const OccupancyGrid& grid, const std::vector<Landmark>& landmarks,
                  const VisibilityOptions& options);

  // Ids of the landmarks visible from `position`, ascending. A landmark is visible when
  // every cell of the Bresenham line from the robot's cell to the landmark's free anchor
  // cell is free, so its own wall cell never hides it and a wall between always does.
  // Const: threads may share one index.
  std::vector<uint64_t> Visible(const Eigen::Vector2d& position) const;

 private:
  const OccupancyGrid& grid_;
  const std::vector<Landmark>& landmarks_;
  VisibilityOptions options_;
  int buckets_x_ = 0;
  int buckets_y_ = 0;
  std::vector<std::vector<uint32_t>> buckets_;  // landmark indices per bucket
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_VISIBILITY_H_
