// Merges the fork candidates that lie close together into one fork (semantic-fork-topology,
// "The centroid of the common region"): a line per road, the perpendicular bisector of its
// closest pair of side points, and the fork at the mean of the lines' intersections.
// DetectForks calls it on the candidates whose scan found a fork.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_MERGE_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_MERGE_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "service/mapping/grid_forks/grid_fork_options.h"
#include "service/mapping/grid_forks/road_scan.h"

namespace placegraph::mapping::grid_forks {

struct ForkCandidate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  RoadScan scan;  // type not NONE
};

struct GridFork {
  core::JunctionType type = core::JunctionType::kNone;  // END, T, L or CROSS
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::vector<Road> roads;  // one per road (the narrowest seen), by direction
  int candidates = 0;       // candidates merged into it
};

// A road's line: the perpendicular bisector of its closest side pair (o1, o2).
struct RoadLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();      // the pair's midpoint
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit, perpendicular to o2 - o1
};
RoadLine RoadLineOf(const Road& road);

// Where two lines cross; none when they are within `min_angle_rad` of parallel.
std::optional<Eigen::Vector2d> LineIntersection(const RoadLine& a, const RoadLine& b, double min_angle_rad);

// Candidates chained within merge_radius_m form one fork (fewer than min_candidates: dropped);
// its type is its candidates' most common (ties: more roads). Its roads are those of the modal
// candidate nearest their centroid, each the narrowest any modal candidate sees within θ_th2 of
// its direction; it sits at the mean of those
// roads' lines' pairwise intersections (pairs within θ_th1 of parallel skipped), or at its modal
// candidates' centroid when no pair crosses or the mean lies more than max_shift_m from it.
std::vector<GridFork> MergeForkCandidates(const std::vector<ForkCandidate>& candidates,
                                          const GridForkOptions& options);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_MERGE_H_
