// Which parts of a grid's free space are corridors: the pieces left when every passage narrower
// than w_min (doors) is closed, each judged by its skeleton's length against its width. The fork
// detector keeps forks in corridors only: a room's corners and furniture make roads too.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_REGIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_REGIONS_H_

#include <cstdint>
#include <vector>

#include "service/mapping/grid_forks/free_space_grid.h"

namespace placegraph::mapping::grid_forks {

class CorridorRegions {
 public:
  // Pieces: 4-connected cells with clearance >= min_clearance_m. A piece is a corridor when the
  // skeleton cells in it (`skeleton`, one per square of spacing_m) give a mean width (twice their
  // mean clearance) <= max_width_m and a length (their count x spacing_m) >= min_aspect x that width.
  CorridorRegions(const FreeSpaceGrid& grid, const std::vector<float>& clearance, const std::vector<GridCell>& skeleton,
                  double min_clearance_m, double spacing_m, double max_width_m, double min_aspect);

  // Whether `c` lies in a corridor piece (false off every piece).
  bool InCorridor(GridCell c) const;

 private:
  const FreeSpaceGrid& grid_;
  std::vector<int32_t> piece_;         // per cell, -1: not passable
  std::vector<uint8_t> is_corridor_;   // per piece
};

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_REGIONS_H_
