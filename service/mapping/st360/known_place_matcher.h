// Known-place matching (departure §3, multi-robot): which live place, of any robot, a keyframe
// resembles by the change test. The segmenter asks it for a robot's first keyframe, after a
// change, after tracking loss, and when no change fired but a mapped place resembles it better.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_KNOWN_PLACE_MATCHER_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_KNOWN_PLACE_MATCHER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "service/mapping/st360/keyframe_store.h"
#include "service/mapping/st360/place_extent_index.h"
#include "service/mapping/st360/place_graph_builder.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class KnownPlaceMatcher {
 public:
  // P_change between keyframes `current` and `reference` (the segmenter's calibrated change test).
  using PChange = std::function<double(uint32_t current, uint32_t reference)>;

  // Keeps references to the store, the index and the graph, which must outlive it.
  KnownPlaceMatcher(const PlaceMatchOptions& options, const KeyframeStore& store, const PlaceExtentIndex& index,
                    const PlaceGraphBuilder& graph, PChange p_change);

  // Per nearby live place, the lowest P_change between keyframe `seq` and its references, lowest
  // first; the robot's own keyframes newer than `own_newer_than` are not compared (Algorithm 1
  // avoids them for a reason).
  std::vector<std::pair<uint64_t, double>> Resemblances(uint32_t seq, std::optional<uint32_t> own_newer_than) const;

  // The place that resembles keyframe `seq` best with P_change <= join_threshold, other than
  // `excluded` (0: none).
  std::optional<uint64_t> Match(uint32_t seq, std::optional<uint32_t> own_newer_than, uint64_t excluded = 0) const;

  // With no change against `reference` (P_change `p_reference`), a nearby known place that
  // resembles keyframe `seq` better by switch_margin than the reference and the current place's
  // own references do: the change test missed a boundary into it.
  std::optional<uint64_t> Better(uint32_t seq, uint32_t reference, uint64_t current, double p_reference) const;

 private:
  PlaceMatchOptions options_;
  const KeyframeStore& store_;
  const PlaceExtentIndex& index_;
  const PlaceGraphBuilder& graph_;
  PChange p_change_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_KNOWN_PLACE_MATCHER_H_
