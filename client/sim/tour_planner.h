// Plans the fleet's tours: a seeded start in free space per robot and an A* route that
// visits rooms, every reachable room at least once across the fleet. FleetSimulator calls it.
#ifndef PLACEGRAPH_CLIENT_SIM_TOUR_PLANNER_H_
#define PLACEGRAPH_CLIENT_SIM_TOUR_PLANNER_H_

#include <cstdint>
#include <vector>

#include "client/sim/path_planner.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct TourOptions {
  int num_robots = 3;           // robots in the fleet
  uint64_t seed = 1;            // starts and the order rooms are visited in
  PathPlannerOptions planner;   // robot radius, smoothing
  int min_goals_per_robot = 2;  // a robot given fewer rooms also visits random reachable points
  int revisits_per_robot = 3;   // after its own rooms, a robot goes back to this many rooms drawn from all

  // Names the broken rule: num_robots >= 1, min_goals_per_robot >= 0, revisits_per_robot >= 0,
  // planner valid.
  Status Validate() const;
};

struct Tour {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> goals;  // in visiting order
  std::vector<uint32_t> goal_labels;   // room label at each goal (0: not in a room)
  std::vector<Eigen::Vector2d> path;   // start, ..., last goal, world metres
};

struct TourPlan {
  std::vector<Tour> tours;                 // one per robot, robot i at [i]
  std::vector<uint32_t> unreachable_rooms;  // labels with no traversable cell joined to the starts
};

// Robots start in the largest connected traversable region (for the planner's radius);
// each room's goal is its traversable cell there nearest to the room's centroid. Rooms
// are shuffled and dealt round-robin; then each robot revisits revisits_per_robot rooms
// drawn from all of them (a draw equal to its last goal is skipped). FAILED_PRECONDITION when there is no traversable
// cell at all; INVALID_ARGUMENT for invalid options.
Result<TourPlan> PlanTours(const World& world, const TourOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_TOUR_PLANNER_H_
