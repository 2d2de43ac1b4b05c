// A* on an occupancy grid for a disc-shaped robot: obstacles are inflated by its radius,
// moves are 8-connected with an octile heuristic. The tour planner calls it for every leg.
#ifndef PLACEGRAPH_CLIENT_SIM_PATH_PLANNER_H_
#define PLACEGRAPH_CLIENT_SIM_PATH_PLANNER_H_

#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct PathPlannerOptions {
  double robot_radius_m = 0.25;  // no part of the robot's disc may overlap a blocked cell
  bool unknown_is_obstacle = true;  // unknown cells block like occupied ones
  bool smooth = true;  // shortcut the grid path where the straight line stays traversable

  // Names the broken rule: robot_radius_m >= 0.
  Status Validate() const;
};

class PathPlanner {
 public:
  // Inflates `grid` once; the planner keeps no reference to it. Options must be valid.
  PathPlanner(const OccupancyGrid& grid, const PathPlannerOptions& options);

  // World waypoints from `start` to `goal` (both included; consecutive points are grid
  // neighbours, or further apart after smoothing). INVALID_ARGUMENT when an end is not
  // traversable, NOT_FOUND when no path connects them. Const, so threads may share it.
  Result<std::vector<Eigen::Vector2d>> Plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;

  // True when the robot's disc centred on this cell touches no blocked cell.
  bool IsTraversable(CellIndex c) const {
    return geometry_.Contains(c) && traversable_[geometry_.Index(c)] != 0;
  }
  // True when every point of the segment is over a traversable cell (sampled densely).
  bool SegmentIsTraversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  const GridGeometry& geometry() const { return geometry_; }
  // One byte per cell, non-zero = traversable.
  const std::vector<uint8_t>& traversable() const { return traversable_; }

 private:
  std::vector<Eigen::Vector2d> Shortcut(const std::vector<Eigen::Vector2d>& path) const;

  GridGeometry geometry_;
  PathPlannerOptions options_;
  std::vector<uint8_t> traversable_;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_PATH_PLANNER_H_
