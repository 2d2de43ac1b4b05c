// The place layer under construction: places with their keyframes and semantics, edges robots
// walked, merges that keep ids stable and migrate edges. The 360ST segmenter drives it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_GRAPH_BUILDER_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_GRAPH_BUILDER_H_

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/core/place_graph.h"
#include "service/mapping/st360/change_log.h"
#include "service/mapping/st360/class_counts.h"

namespace placegraph::mapping::st360 {

class PlaceGraphBuilder {
 public:
  // A new empty live place; ids count 1, 2, 3, ... and are never reused.
  uint64_t CreatePlace(ChangeLog& log);

  // Adds a keyframe at `position` to live place `place`: centroid, extent, robots, and per class
  // the largest count any one of its keyframes saw (the number of such objects in the place,
  // since one object is detected from many keyframes). `seq` is the caller's number for it.
  void AddKeyframe(uint64_t place, const core::KeyframeRef& keyframe, uint32_t seq, const Eigen::Vector2d& position,
                   const ClassCounts& objects, ChangeLog& log);
  // Late detections of one of its keyframes.
  void AddObjects(uint64_t place, const ClassCounts& objects, ChangeLog& log);

  // A robot walked from live place `from` to live place `to` (different): the edge is created or
  // counts one more traversal.
  void Traverse(uint64_t from, uint64_t to, ChangeLog& log);

  // Live `source` joins live `target` (different): keyframes, semantics and robots move over;
  // `source` and every place merged into it before record merged_into = target; their edges move
  // to `target`, an edge that would become a loop or a twin of one `target` has is removed (a
  // twin's traversals are added to the survivor).
  void Merge(uint64_t source, uint64_t target, ChangeLog& log);

  // Keyframes `moving` (seqs of live `place`, some but not all of them, among the latest to join
  // it) leave it for a new live place, whose id is returned: a stretch the change test missed.
  // `position` and `objects` give each keyframe's. A place of up to kExactSplitKeyframes kept
  // keyframes has everything computed again; a larger one (a corridor network: the cost must not
  // grow with it) only its centroid and sightings, its extent, robots and per-class maxima stay.
  static constexpr size_t kExactSplitKeyframes = 4096;
  uint64_t Split(uint64_t place, const std::set<uint32_t>& moving,
                 const std::function<Eigen::Vector2d(uint32_t)>& position,
                 const std::function<const ClassCounts&(uint32_t)>& objects, ChangeLog& log);

  // The live place `place` ended in (itself when live); 0 for 0.
  uint64_t Live(uint64_t place) const;
  bool IsLive(uint64_t place) const;
  const core::Place& place(uint64_t id) const { return places_.at(id); }
  size_t keyframe_count(uint64_t place) const { return places_.at(place).keyframes.size(); }
  // The seqs of a live place's keyframes, in the order of Place::keyframes.
  const std::vector<uint32_t>& seqs(uint64_t place) const { return state_.at(place).seqs; }
  // Live places sharing an edge with live `place`, ascending.
  std::vector<uint64_t> Neighbours(uint64_t place) const;

  const std::map<uint64_t, core::Place>& places() const { return places_; }
  const std::map<uint64_t, core::PlaceEdge>& edges() const { return edges_; }

 private:
  struct PlaceState {
    Eigen::Vector2d position_sum = Eigen::Vector2d::Zero();
    std::vector<uint32_t> seqs;      // parallel to Place::keyframes while live
    std::vector<uint64_t> absorbed;  // every place merged into this one, directly or not
    std::set<uint64_t> edges;        // ids of the edges touching it
  };

  void RemoveEdge(uint64_t edge_id, ChangeLog& log);
  void RefreshLength(core::PlaceEdge& edge);
  // Lengths of the edges touching `place`, whose centroid moved; changed ones are logged.
  void RefreshLengths(uint64_t place, ChangeLog& log);

  std::map<uint64_t, core::Place> places_;
  std::map<uint64_t, core::PlaceEdge> edges_;
  std::unordered_map<uint64_t, PlaceState> state_;
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> edge_between_;  // (low, high) -> edge id
  // By place id (ids are dense from 1): Place::merged_into again, so Live() is one array read
  // however many places the map holds.
  std::vector<uint64_t> merged_into_{0};
  uint64_t next_place_ = 1;
  uint64_t next_edge_ = 1;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_GRAPH_BUILDER_H_
