// The localize request a robot would send having travelled a path of the map exactly: node types,
// lengths, turns and every visible object as the map has them. Tests and bench/localize make
// their queries from it (adding their own noise); it is the evaluation function's inverse.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_OBSERVATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_OBSERVATION_H_

#include <cstdint>
#include <random>
#include <vector>

#include "service/core/queries.h"
#include "service/mapping/localization/localization_map.h"

namespace placegraph::mapping::localization {

struct PathTravel {
  std::vector<uint32_t> edges;  // consecutive directed edges, at least one
  // Where on the first edge travel began (m from its start); > 0: the first node is missed (Eq. 1).
  double start_m = 0;
  // How far along the last edge the robot is; < its length: still inside (the last step kNone).
  double end_m = 0;
};

// A random walk of `steps` consecutive edges (U-turns allowed), beginning at its first edge's
// start or inside it and ending at its last edge's end or inside it; always with a node in it.
// The map must have edges.
PathTravel RandomTravel(const LocalizationMap& map, int steps, std::mt19937_64& rng);

// The request for `travel`: objects of the part travelled, d_n from where each step began.
core::LocalizeRequest ObservePath(const LocalizationMap& map, const PathTravel& travel);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_OBSERVATION_H_
