// Draws a place map over its floor plan for a person to look at: each place in its own colour,
// its keyframes, the robots' tracks, the place edges and the place ids. `placegraph-eval --png`.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_
#define PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "client/eval/place_scorer.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct RenderedKeyframe {
  std::string robot_id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // as the robot reported it, world metres
  uint64_t place_id = 0;                               // live place; 0: none
  bool relocalized = false;  // first keyframe after tracking was lost: no track line leads to it
};

struct RenderOptions {
  int pixels_per_cell = 2;  // the plan's cells drawn this many pixels wide
  std::string title;        // one line drawn at the top left (plan and scores); empty: none
  Status Validate() const;  // pixels_per_cell in [1, 8]
};

// Writes a PNG: walls dark, free space white, ground-truth door lines and specks (free cells of
// no room) light grey; each robot's track thin grey (broken where tracking was lost); keyframes as dots in their place's colour
// (haloed black crosses when unplaced); edges between place centroids; each place id at its centroid,
// red when `verdicts` call it a false positive. `keyframes` are in order per robot.
// Errors: invalid options, kInternal naming the file when OpenCV cannot write it.
Status RenderPlaces(const sim::World& world, const std::vector<RenderedKeyframe>& keyframes,
                    const std::vector<std::pair<uint64_t, uint64_t>>& edges,
                    const std::vector<NodeVerdict>& verdicts, const std::filesystem::path& png,
                    const RenderOptions& options);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLACE_RENDER_H_
