#include "service/mapping/st360/scene_reference_selector.h"

#include <cassert>
#include <limits>

namespace placegraph::mapping::st360 {

SceneReferenceSelector::SceneReferenceSelector(const SceneReferenceOptions& options)
    : options_(options), grid_(options.cell_size_m, options.max_keyframes_per_cell) {}

std::optional<uint32_t> SceneReferenceSelector::Add(uint32_t seq, const Eigen::Vector2d& position, bool leads_place) {
  if (leads_place) {
    assert(!last_leader_ || *last_leader_ < seq);
    last_leader_ = seq;
  }
  return grid_.Insert(seq, position);
}

std::optional<uint32_t> SceneReferenceSelector::Select(const Eigen::Vector2d& current) const {
  // Lines 2-6: the nearest keyframe with D > 1 m.
  std::optional<uint32_t> reference;
  double best = std::numeric_limits<double>::infinity();
  grid_.ForEachNear(current, options_.search_radius_m, [&](const KeyframeGrid::Entry& e) {
    const double d = (e.position - current).norm();
    if (d <= options_.min_translation_m) return;
    if (d < best || (d == best && e.seq > *reference)) {
      best = d;
      reference = e.seq;
    }
  });
  // Lines 7-10: a place started since then moves the reference to its first keyframe (Fig. 3).
  if (last_leader_ && (!reference || *last_leader_ > *reference)) reference = last_leader_;
  return reference;
}

}  // namespace placegraph::mapping::st360
