// The junction layers bench/localize searches: a building-like grid of junctions (columns and
// rows of random widths, so corridor lengths vary as in real floors; 10 % of corridors walled
// off), types from each junction's corridors, 0-6 objects of 9 classes on each corridor.
#ifndef PLACEGRAPH_BENCH_LOCALIZE_GENERATED_JUNCTION_MAP_H_
#define PLACEGRAPH_BENCH_LOCALIZE_GENERATED_JUNCTION_MAP_H_

#include <cstdint>
#include <vector>

#include "service/core/queries.h"

namespace placegraph::bench {

struct GeneratedJunctionLayer {
  std::vector<core::JunctionInfo> junctions;
  std::vector<core::CorridorEdgeInfo> edges;
  std::vector<core::EdgeObject> objects;
};

inline constexpr uint16_t kGeneratedObjectClasses = 9;

// About `junctions` junctions (the nearest square grid); the same for the same seed.
GeneratedJunctionLayer MakeJunctionLayer(size_t junctions, uint64_t seed);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_LOCALIZE_GENERATED_JUNCTION_MAP_H_
