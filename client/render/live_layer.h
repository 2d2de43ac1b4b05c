// Turns a map's place layer as placegraphd lists it (keyframes, places with merge targets and
// neighbours) into what the renderer draws. `placegraph render` calls it on its query replies.
#ifndef PLACEGRAPH_CLIENT_RENDER_LIVE_LAYER_H_
#define PLACEGRAPH_CLIENT_RENDER_LIVE_LAYER_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "client/render/place_render.h"
#include "service/core/queries.h"

namespace placegraph::render {

// What `placegraph render` asks placegraphd for: the place layer (every keyframe and place, one
// map_query reply) and the junction layer (the junctions service).
struct MapLayers {
  Status status;
  core::MapQueryReply places;
  core::JunctionsReply junctions;
};

struct LiveLayer {
  std::vector<RenderedKeyframe> keyframes;           // by robot, then keyframe id (track order)
  std::vector<std::pair<uint64_t, uint64_t>> edges;  // between live places, first < second, once each
  size_t live_places = 0;                            // places not merged into another
};

// Each keyframe's place followed through merged_into to the live place it ended in (a merge cycle
// stops after as many hops as there are places); relocalized keyframes start a new track piece.
LiveLayer MakeLiveLayer(const std::vector<core::KeyframeInfo>& keyframes, const std::vector<core::PlaceInfo>& places);

}  // namespace placegraph::render

#endif  // PLACEGRAPH_CLIENT_RENDER_LIVE_LAYER_H_
