// placegraph-eval's drawing of a scored map: the renderer of client/render with the places the
// scorer judged false positives labelled red. `placegraph-eval --png` and `score --png` call it.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_
#define PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "client/eval/place_scorer.h"
#include "client/render/place_render.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

using render::RenderedKeyframe;
using render::RenderOptions;

// render::RenderPlaces with the ids of the nodes `verdicts` do not call true positives in red.
Status RenderPlaces(const sim::World& world, const std::vector<RenderedKeyframe>& keyframes,
                    const std::vector<std::pair<uint64_t, uint64_t>>& edges,
                    const std::vector<NodeVerdict>& verdicts, const std::filesystem::path& png,
                    const RenderOptions& options);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_
