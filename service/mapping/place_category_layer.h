// The category of every place of a map from its keyframes' classifier vectors: each place's
// posterior is PlaceCategoryFilter run over the vectors of the keyframes it holds in the robots'
// order (stamp, then robot and keyframe id), so neither DDS timing nor merges and keyframes moving
// between places change a label. The mapping worker keeps one per map, fed as the sequencer
// releases the vectors (a replayed log gives the same labels).
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_LAYER_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_LAYER_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "service/core/place_graph.h"
#include "service/mapping/place_category_filter.h"

namespace placegraph::mapping {

class PlaceCategoryLayer {
 public:
  // `names` (>= 1) is the map's list; `options` must validate for it (asserted).
  PlaceCategoryLayer(std::vector<std::string> names, const CategoryFilterOptions& options);

  // Takes a keyframe's vector (CheckCategoryVector holds for names().size()). False, and nothing
  // changes, when the keyframe has one already: the first one stands, as the store keeps it.
  bool Add(const core::KeyframeRef& keyframe, int64_t stamp_ns, const std::vector<float>& probabilities);
  bool Has(const core::KeyframeRef& keyframe) const { return vectors_.count(keyframe) > 0; }

  struct Label {
    std::string category;      // the maximum a posteriori category
    double probability = 0.0;  // its posterior
    uint32_t vectors = 0;      // the vectors filtered
  };
  // The label of place `place_id` holding `keyframes`; nullopt when none of them has a vector.
  // Remembers the place's filter, so a place that only gained later vectors costs only those.
  std::optional<Label> LabelOf(uint64_t place_id, const std::vector<core::KeyframeRef>& keyframes);

  const std::vector<std::string>& names() const { return names_; }

 private:
  using Order = std::pair<int64_t, core::KeyframeRef>;  // (stamp, keyframe): the robots' order
  struct Filtered {
    std::vector<Order> taken;  // the vectors the filter took, in order
    PlaceCategoryFilter filter;
  };

  const std::vector<std::string> names_;
  const CategoryFilterOptions options_;
  std::map<core::KeyframeRef, std::pair<int64_t, std::vector<double>>> vectors_;  // (stamp, vector)
  std::map<uint64_t, Filtered> filtered_;  // by place id
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_LAYER_H_
