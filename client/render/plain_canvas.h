// A world to draw a map on when no floor plan is known: free cells only, no walls, no rooms,
// spanning the keyframes. `placegraph render` without --floorplan draws on it.
#ifndef PLACEGRAPH_CLIENT_RENDER_PLAIN_CANVAS_H_
#define PLACEGRAPH_CLIENT_RENDER_PLAIN_CANVAS_H_

#include <vector>

#include "client/render/place_render.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::render {

struct PlainCanvasOptions {
  double resolution = 0.05;   // metres per cell
  double margin_m = 2.0;      // free border around the keyframes' bounding box
  double empty_size_m = 10.0;  // side of the square around the origin when there are no keyframes
  int max_side_cells = 4000;  // refuses larger canvases (far-drifted poses would exhaust memory)
  Status Validate() const;    // resolution > 0, margin >= 0, empty size > 0, max side >= 1
};

// The canvas world named "canvas". Errors: invalid options, kInvalidArgument when the keyframes
// span more than max_side_cells cells on a side (saying how far).
Result<sim::World> MakePlainCanvas(const std::vector<RenderedKeyframe>& keyframes, const PlainCanvasOptions& options);

}  // namespace placegraph::render

#endif  // PLACEGRAPH_CLIENT_RENDER_PLAIN_CANVAS_H_
