// Branch and bound over the map's paths for one observed path: candidate paths grow a segment at
// a time only along edges that fit the segment's length and the measured turn, best upper bound
// of W first (factors <= 1 only shrink it), and are cut when their bound cannot reach the k-th
// best. LocalizePath runs it; path_enumerator is its reference.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_SEARCH_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_SEARCH_H_

#include <cstddef>
#include <vector>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/observed_path.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/ranked_paths.h"

namespace placegraph::mapping::localization {

struct PathSearchStats {
  size_t candidates = 0;  // first-segment edges that fit its length
  size_t evaluated = 0;   // later steps bounded (gates passed)
  size_t completed = 0;   // complete paths scored exactly (the correspondence run)
};

// The same k paths as EnumerateBestPaths, best first. `path` has at least one segment.
std::vector<RankedPath> SearchBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                        const PathLocalizerOptions& options, PathSearchStats* stats = nullptr);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_SEARCH_H_
