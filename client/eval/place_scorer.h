// Scores a place segmentation against ground-truth rooms with 360ST-Mapping's Table I
// definitions (DESIGN.md, "Evaluation"). placegraph-eval calls it on offline and daemon maps.
#ifndef PLACEGRAPH_CLIENT_EVAL_PLACE_SCORER_H_
#define PLACEGRAPH_CLIENT_EVAL_PLACE_SCORER_H_

#include <cstdint>
#include <vector>

namespace placegraph::eval {

// One keyframe as the scorer sees it: where it truly was and where the map put it.
struct ScoredKeyframe {
  uint32_t true_room = 0;  // ground-truth room label; 0: outside every room (door line, clutter)
  uint64_t place_id = 0;   // the live place holding it after merges; 0: the map gave it none
};

// How one place node was judged.
struct NodeVerdict {
  uint64_t place_id = 0;
  uint32_t room = 0;            // the room holding most of its keyframes; 0: none of them in a room
  bool true_positive = false;   // the first node assigned to `room`
  uint32_t keyframes = 0;       // all its keyframes
  uint32_t room_keyframes = 0;  // those standing in `room`
};

struct PlaceScore {
  int64_t tp = 0;   // rooms with at least one node assigned (the first such node counts)
  int64_t fp = 0;   // every further node of a room, and nodes with no room at all
  int64_t fn = 0;   // visited rooms with no node assigned
  int64_t ntn = 0;  // nodes built: distinct live place ids
  int64_t rtn = 0;  // rooms visited: distinct non-zero true rooms
  double precision = 0.0;  // tp / ntn (0 when ntn is 0)
  double recall = 0.0;     // tp / rtn (0 when rtn is 0)
  double rr = 0.0;         // (ntn - rtn) / rtn, the redundancy rate (0 when rtn is 0)
  // Not Table I: the share of TP nodes whose category guess is their room's (category_scorer.h);
  // ScorePlaces leaves it 0, the evaluation fills it.
  double category_accuracy = 0.0;
  int64_t categories_judged = 0;  // the TP nodes it is over; 0: not scored (no truth categories)
  std::vector<NodeVerdict> nodes;  // in the order of each node's first keyframe
};

// Table I of 360ST-Mapping over `keyframes` (in arrival order, which orders the nodes):
// - a room is visited when any keyframe stands in it, whether or not the map placed that keyframe;
// - a node is a distinct non-zero place id; keyframes with place id 0 belong to no node;
// - a node is assigned the room holding most of its keyframes, ignoring keyframes with room 0;
//   a tie goes to the lower room label;
// - per room, the node whose first keyframe came first is the TP, later ones are FP;
// - a node whose keyframes all have room 0 matches no room: it counts in NTN and as a FP, so
//   TP + FP = NTN and TP + FN = RTN always hold.
PlaceScore ScorePlaces(const std::vector<ScoredKeyframe>& keyframes);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PLACE_SCORER_H_
