#include "client/eval/place_render.h"

#include <set>

namespace placegraph::eval {

Status RenderPlaces(const sim::World& world, const std::vector<RenderedKeyframe>& keyframes,
                    const std::vector<std::pair<uint64_t, uint64_t>>& edges,
                    const std::vector<NodeVerdict>& verdicts, const std::filesystem::path& png,
                    const RenderOptions& options) {
  std::set<uint64_t> false_positives;
  for (const NodeVerdict& v : verdicts) {
    if (!v.true_positive) false_positives.insert(v.place_id);
  }
  return render::RenderPlaces(world, keyframes, edges, false_positives, png, options);
}

}  // namespace placegraph::eval
