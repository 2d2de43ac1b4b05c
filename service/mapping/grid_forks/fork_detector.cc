#include "service/mapping/grid_forks/fork_detector.h"

#include "service/mapping/grid_forks/corridor_regions.h"
#include "service/mapping/grid_forks/road_scan.h"
#include "service/mapping/grid_forks/wall_clearance.h"

namespace placegraph::mapping::grid_forks {

Result<ForkMap> DetectForks(const FreeSpaceGrid& grid, const GridForkOptions& options) {
  if (Status s = grid.Validate(); !s.ok()) return s;
  if (Status s = options.Validate(); !s.ok()) return s;
  const std::vector<float> clearance = WallClearance(grid);
  const std::vector<GridCell> skeleton = SkeletonCandidates(
      grid, clearance, 0.5 * options.min_road_width_m, options.candidate_spacing_m, options.skeleton_angle_deg);
  const CorridorRegions corridors(grid, clearance, skeleton, 0.5 * options.min_road_width_m,
                                  options.candidate_spacing_m, options.corridor_max_width_m, options.corridor_min_aspect);
  std::vector<ForkCandidate> candidates;
  for (const GridCell cell : skeleton) {
    if (!corridors.InCorridor(cell)) continue;
    const Eigen::Vector2d p = grid.CentreOf(cell);
    RoadScan scan = ScanRoads(grid, clearance, p, options);
    if (scan.type == core::JunctionType::kNone) continue;
    candidates.push_back({p, std::move(scan)});
  }
  ForkMap map;
  map.forks = MergeForkCandidates(candidates, options);
  std::vector<Eigen::Vector2d> positions;
  positions.reserve(map.forks.size());
  for (const GridFork& f : map.forks) positions.push_back(f.position);
  map.corridors = LinkForks(grid, clearance, positions, options.min_road_width_m);
  return map;
}

}  // namespace placegraph::mapping::grid_forks
