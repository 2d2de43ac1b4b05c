// The exhaustive reference for the path search: every path of the map that fits the observed
// segments' length and turn gates, each scored with W, the k best kept. Tests and bench/localize
// check the search against it; it costs the whole map to a power of the path's length.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_ENUMERATOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_ENUMERATOR_H_

#include <vector>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/observed_path.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/ranked_paths.h"

namespace placegraph::mapping::localization {

// The k best paths, best first (RankedPaths' order). `path` has at least one segment.
std::vector<RankedPath> EnumerateBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                           const PathLocalizerOptions& options);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_ENUMERATOR_H_
