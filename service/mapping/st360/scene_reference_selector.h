// Algorithm 1 of 360ST-Mapping for one robot: picks the keyframe a new keyframe is compared with,
// avoiding the trap of Fig. 3. The segmenter keeps one per robot and feeds it decided keyframes.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_SCENE_REFERENCE_SELECTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_SCENE_REFERENCE_SELECTOR_H_

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "service/mapping/st360/keyframe_grid.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class SceneReferenceSelector {
 public:
  explicit SceneReferenceSelector(const SceneReferenceOptions& options);

  // Remembers a valid keyframe of this robot once its place is decided; `leads_place` when it
  // started the robot's stay in a place (a new place, or one it joined). Seqs must increase.
  // Returns the keyframe a full cell let go, if any.
  std::optional<uint32_t> Add(uint32_t seq, const Eigen::Vector2d& position, bool leads_place);

  // Algorithm 1 for a keyframe at `current`: lines 2-6, the nearest remembered keyframe farther
  // than min_translation_m (ties to the newest); lines 7-10, replaced by the newest keyframe that
  // led a place after it (or at all, when none is that far). nullopt when neither exists.
  std::optional<uint32_t> Select(const Eigen::Vector2d& current) const;

  // The newest keyframe that led a place, if any.
  std::optional<uint32_t> last_leader() const { return last_leader_; }

 private:
  SceneReferenceOptions options_;
  KeyframeGrid grid_;
  std::optional<uint32_t> last_leader_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_SCENE_REFERENCE_SELECTOR_H_
