// Which place segmentation algorithm a map uses and its parameters. The daemon's config and
// placegraph-eval fill it; CreatePlaceSegmenter reads it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_

#include "service/core/status.h"
#include "service/mapping/st360/st360_options.h"
#include "service/options/option_table.h"

namespace placegraph::mapping {

enum class SegmenterAlgorithm { kSt360 = 0 };

struct PlaceSegmenterOptions {
  SegmenterAlgorithm algorithm = SegmenterAlgorithm::kSt360;  // the only one so far
  st360::St360Options st360;  // used when algorithm is kSt360
  // One part of 360ST-Mapping switched off over `st360` (the paper's ablations, Table I); the
  // segmenter runs with st360::WithAblation(st360, ablation). Set by --ablate.
  st360::Ablation ablation = st360::Ablation::kNone;

  // The broken rule of the chosen algorithm's options (with the ablation applied), its member
  // path prefixed with "st360.".
  Status Validate() const;
  bool operator==(const PlaceSegmenterOptions&) const = default;
};

// "algorithm" and every st360 member by its path ("st360.change.th"), with a comment. `ablation`
// is not in it: the daemon and placegraph-eval take it as --ablate.
const options::OptionTable<PlaceSegmenterOptions>& PlaceSegmenterOptionTable();

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_
