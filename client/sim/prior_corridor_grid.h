// A corridor grid as a building's prior junction layer (what placegraph import-grid sends), and the
// observation a robot makes driving a path of it. The localize integration test and bench/localize
// give it to a real placegraphd and localize paths whose truth they know.
#ifndef PLACEGRAPH_CLIENT_SIM_PRIOR_CORRIDOR_GRID_H_
#define PLACEGRAPH_CLIENT_SIM_PRIOR_CORRIDOR_GRID_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "service/core/queries.h"

namespace placegraph::sim {

struct PriorGridOptions {
  int columns = 10;                 // junctions along x
  int rows = 10;                    // along y
  double min_spacing_m = 6;         // each gap between neighbouring columns (rows) is drawn in
  double max_spacing_m = 18;        // [min, max), so corridor lengths tell edges apart
  double missing_edge_probability = 0.15;  // each inner corridor is walled off with this chance
  double length_excess = 0.1;       // a corridor's length is its straight length times [1, 1 + this)
  uint64_t seed = 1;
};

// A columns x rows lattice of junctions, each corridor a little longer than its straight line; types from
// each junction's corridors: END (1), L (2 at a right angle), T (3, and 2 in a straight line: a
// side opening), CROSS (4). Junctions without corridors are left out.
core::ImportPriorRequest MakePriorCorridorGrid(const std::string& map_id, const PriorGridOptions& options);

// The id placegraphd lists prior junction `index` under (core::kPriorIdBase + 1 + index).
uint64_t PriorJunctionId(size_t index);

// `edges` corridors from a random junction, never straight back, as junction indices; shorter
// when it reaches a dead end.
std::vector<size_t> RandomWalk(const core::ImportPriorRequest& grid, int edges, uint64_t seed);

// What a robot reports driving `walk` (junction indices) from its first junction, which it
// detects: each step ends at the next junction, its type, the corridor's length and the turn
// taken there into the next corridor (left positive; 0 at the last).
core::LocalizeRequest ObserveWalk(const core::ImportPriorRequest& grid, const std::vector<size_t>& walk);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_PRIOR_CORRIDOR_GRID_H_
