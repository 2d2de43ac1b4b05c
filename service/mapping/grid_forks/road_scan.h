// The roads a candidate point sees (semantic-fork-topology Fig. 4): unobstructed sectors of a
// ray scan, each road's narrowest width from matched points on its two sides, spurious roads and
// straight corridors dropped by the width, length and angle thresholds, the fork type by road count.
// DetectForks calls it for every skeleton candidate.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_ROAD_SCAN_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_ROAD_SCAN_H_

#include <vector>

#include <Eigen/Core>

#include "service/core/queries.h"
#include "service/mapping/grid_forks/free_space_grid.h"
#include "service/mapping/grid_forks/grid_fork_options.h"

namespace placegraph::mapping::grid_forks {

struct Road {
  double direction_rad = 0.0;  // mean direction of its deep rays, from the scan point
  double width_m = 0.0;        // narrowest width: the closest matched pair of side points, or less
                               // when the free space at the pair's midpoint is narrower (a door)
  double length_m = 0.0;       // how far it carries on beyond that pair (capped by the scan depth)
  Eigen::Vector2d side_a = Eigen::Vector2d::Zero();  // the closest pair: o1 on one side, ...
  Eigen::Vector2d side_b = Eigen::Vector2d::Zero();  // ... o2 on the other
  int deep_rays = 0;
};

struct RoadScan {
  core::JunctionType type = core::JunctionType::kNone;  // by road count; NONE on a straight road or in open space
  std::vector<Road> roads;                              // the roads kept, by direction
};

// Scans from `point` (a free cell's centre) with the options' rays; `clearance` is
// WallClearance(grid). Options must validate.
RoadScan ScanRoads(const FreeSpaceGrid& grid, const std::vector<float>& clearance, const Eigen::Vector2d& point,
                   const GridForkOptions& options);

// The road type by count once spurious roads are gone: 1 END, 2 L (NONE when within θ_th1 of
// opposite: a straight road), 3 T, 4+ CROSS, none NONE.
core::JunctionType TypeOfRoads(const std::vector<Road>& roads, double theta_th1_deg);

// The smallest angle between two directions, in [0, π].
double IncludedAngle(double a_rad, double b_rad);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_ROAD_SCAN_H_
