// A spatial index over the extents of places: per grid cell, a few reference keyframes of each
// place that has keyframes there. The segmenter asks it which places, of any robot, lie near a
// new keyframe, and compares the keyframe with their references.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_EXTENT_INDEX_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_EXTENT_INDEX_H_

#include <cstdint>
#include <functional>
#include <set>
#include <utility>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "service/mapping/st360/block_grid.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class PlaceExtentIndex {
 public:
  explicit PlaceExtentIndex(const PlaceMatchOptions& options) : options_(options) {}

  // Offers keyframe `seq` at `position` as a reference of live place `place`: kept while the
  // place has fewer than references_per_cell there and the cell is not full (true: kept; a kept
  // reference stays for good).
  bool Offer(uint64_t place, uint32_t seq, const Eigen::Vector2d& position);
  // Live `source` was merged into `target`: its references become the target's.
  void Relabel(uint64_t source, uint64_t target);
  // Keyframes (seq, position) of `source` were split off into `target`: those of them that are
  // references become the target's.
  void Reassign(uint64_t source, const std::vector<std::pair<uint32_t, Eigen::Vector2d>>& keyframes, uint64_t target);

  struct Candidate {
    uint64_t place = 0;
    double distance_m = 0.0;           // to its nearest reference
    std::vector<uint32_t> references;  // nearest first, at most max_references_per_place
  };
  // The positions of live `place`'s references within `radius` of `p` whose seq `skip` passes over not.
  std::vector<Eigen::Vector2d> ReferencesOf(uint64_t place, const Eigen::Vector2d& p, double radius,
                                            const std::function<bool(uint32_t)>& skip) const;
  // Places with a reference within `radius` of `p`, nearest first, at most
  // max_candidate_places; references for which `skip(seq)` is true are ignored.
  std::vector<Candidate> Near(const Eigen::Vector2d& p, double radius,
                              const std::function<bool(uint32_t)>& skip) const;

 private:
  struct Entry {
    uint64_t place = 0;
    uint32_t seq = 0;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
  };

  // Every entry within `radius` of `p` that `skip` passes over not, with its distance.
  void ForEachWithin(const Eigen::Vector2d& p, double radius, const std::function<bool(uint32_t)>& skip,
                     const std::function<void(const Entry&, double)>& visit) const;
  // References of `source` in `cells` for which `moves(seq)` holds become `target`'s.
  void MoveReferences(uint64_t source, uint64_t target, const std::vector<GridCell>& cells,
                      const std::function<bool(uint32_t)>& moves);

  PlaceMatchOptions options_;
  BlockGrid<std::vector<Entry>> cells_;
  std::unordered_map<uint64_t, std::vector<GridCell>> cells_of_;  // per place, the cells it has entries in
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_PLACE_EXTENT_INDEX_H_
