// A map's place layer as placegraphd lists it (PlaceInfo with merge targets and neighbours),
// resolved to live places: the renderer, placegraph-eval and the CLI read listed layers with it.
#ifndef PLACEGRAPH_SERVICE_CORE_LISTED_PLACE_LAYER_H_
#define PLACEGRAPH_SERVICE_CORE_LISTED_PLACE_LAYER_H_

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "service/core/queries.h"

namespace placegraph::core {

class ListedPlaceLayer {
 public:
  // `places` outlives the layer (it is read, not copied).
  explicit ListedPlaceLayer(const std::vector<PlaceInfo>& places);

  // The live place `place_id` ended in, following merged_into (itself when live or unlisted; 0
  // for 0); bounded by the number of places against a merge cycle.
  uint64_t Live(uint64_t place_id) const;
  // Edges between live places (each listed live place's neighbours, resolved), first < second,
  // once each, no place with itself.
  std::vector<std::pair<uint64_t, uint64_t>> LiveEdges() const;
  size_t live_count() const;

 private:
  const std::vector<PlaceInfo>& places_;
  std::map<uint64_t, uint64_t> merged_into_;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_LISTED_PLACE_LAYER_H_
