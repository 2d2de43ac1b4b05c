// Draws a place map for a person to look at: each place in its own colour, its keyframes, the
// robots' tracks, the place edges and the place ids. placegraph-eval and `placegraph render` call it.
#ifndef PLACEGRAPH_CLIENT_RENDER_PLACE_RENDER_H_
#define PLACEGRAPH_CLIENT_RENDER_PLACE_RENDER_H_

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "client/sim/world.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::render {

struct RenderedKeyframe {
  std::string robot_id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // as the robot reported it, world metres
  uint64_t place_id = 0;                               // live place; 0: none
  bool relocalized = false;  // first keyframe after tracking was lost: no track line leads to it
};

struct RenderOptions {
  int pixels_per_cell = 2;  // the plan's cells drawn this many pixels wide
  std::string title;        // one line drawn at the top left (plan and scores); empty: none
  // The junction layer, drawn over the places: each corridor edge a thick orange line between its
  // junctions, each junction a marker by type (END square, T triangle, L diamond, CROSS star) with
  // its id. Empty: none drawn.
  std::vector<core::JunctionInfo> junctions;
  std::vector<core::CorridorEdgeInfo> corridors;
  Status Validate() const;  // pixels_per_cell in [1, 8]
};

// Writes a PNG of `world`'s grid: walls dark, free space white, and, when the world has room
// labels, the free cells of no room (door lines, specks) light grey; each robot's track thin grey
// (broken where tracking was lost); keyframes as dots in their place's colour (haloed black crosses
// when unplaced); edges between place centroids; each place id at its centroid, red for the ids in
// `flagged_places`. `keyframes` are in order per robot.
// Errors: invalid options, kInternal naming the file when OpenCV cannot write it (nothing written).
Status RenderPlaces(const sim::World& world, const std::vector<RenderedKeyframe>& keyframes,
                    const std::vector<std::pair<uint64_t, uint64_t>>& edges,
                    const std::set<uint64_t>& flagged_places, const std::filesystem::path& png,
                    const RenderOptions& options);

}  // namespace placegraph::render

#endif  // PLACEGRAPH_CLIENT_RENDER_PLACE_RENDER_H_
