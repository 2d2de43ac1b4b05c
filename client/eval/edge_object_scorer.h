// Scores edge objects against the simulator's truth: how well tracks link one object's detections
// (link precision and recall) and how close the stored objects stand to the true ones.
// placegraph-eval edge-objects calls it once per association rule.
#ifndef PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_SCORER_H_
#define PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_SCORER_H_

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/mapping/edge_objects/object_tracker.h"

namespace placegraph::eval {

// The true object of each detection: (robot, keyframe id) -> object id per detection index (0: false positive).
using DetectionTruth = std::map<std::pair<std::string, uint64_t>, std::vector<uint32_t>>;

struct LinkScore {
  size_t links = 0;       // consecutive detections the tracks joined
  size_t correct = 0;     // ... that are of one true object
  size_t true_links = 0;  // consecutive detections of one true object by one robot within the gap
  double precision = 0, recall = 0;
};

// Links within `tracks` against `truth`; a true link joins two detections of one object by one
// robot at most `max_gap_keyframes` keyframe ids apart with none of it between.
LinkScore ScoreLinks(const std::vector<std::pair<std::string, mapping::edge_objects::TrackedObject>>& tracks,
                     const DetectionTruth& truth, int max_gap_keyframes);

struct PlacedPoint {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct PositionScore {
  size_t objects = 0;          // stored
  size_t matched = 0;          // within the radius of a true object of their class (each true one once)
  double precision = 0;        // matched / objects
  double median_error_m = 0, mean_error_m = 0;  // of the matched
};

// Stored objects against true ones, matched nearest first within `radius_m`.
PositionScore ScorePositions(const std::vector<PlacedPoint>& stored, const std::vector<PlacedPoint>& truth,
                             double radius_m);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_EDGE_OBJECT_SCORER_H_
