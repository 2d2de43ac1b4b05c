// What a place segmentation made of a run: the live place of each keyframe and the place edges.
// Filled by the offline mapping or read back from a daemon; the scorer and the renderer read it.
#ifndef PLACEGRAPH_CLIENT_EVAL_MAPPED_RUN_H_
#define PLACEGRAPH_CLIENT_EVAL_MAPPED_RUN_H_

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "client/eval/place_scorer.h"
#include "service/core/place_graph.h"

namespace placegraph::eval {

struct MappedRun {
  std::map<core::KeyframeRef, uint64_t> place_of;      // live place per keyframe; absent or 0: none
  std::vector<std::pair<uint64_t, uint64_t>> edges;  // live places a robot walked between, first < second
  std::map<uint64_t, std::string> category_of;       // live place -> its category guess ("": none)
};

// The scorer's input: each keyframe of `order` with its true room and the place `map` gave it.
// A keyframe without a true room counts as outside every room (0).
std::vector<ScoredKeyframe> JoinTruth(const std::vector<core::KeyframeRef>& order,
                                      const std::map<core::KeyframeRef, uint32_t>& true_rooms,
                                      const MappedRun& map);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_MAPPED_RUN_H_
