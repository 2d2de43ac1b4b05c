// Global merge of topological nodes (360ST §III-F 2): a place with too few keyframes, or whose
// centroid is too close to a neighbour's, joins a surrounding place. The segmenter runs it every
// few keyframes over the places changed since, and at Flush.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_GLOBAL_MERGER_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_GLOBAL_MERGER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <set>

#include "service/mapping/st360/covisibility_calibration.h"
#include "service/mapping/st360/keyframe_store.h"
#include "service/mapping/st360/place_affinity.h"
#include "service/mapping/st360/place_extent_index.h"
#include "service/mapping/st360/place_graph_builder.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class GlobalMerger {
 public:
  // `change` is the change test a merge must pass when require_same_scene; surrounding places
  // are those with an edge and those indexed within `neighbour_radius_m` of the place's keyframes.
  // `calibration` (owned by the caller, outliving this) scales R_Co in those tests.
  GlobalMerger(const GlobalMergeOptions& options, const ChangeOptions& change, double neighbour_radius_m,
               const CovisibilityCalibration& calibration)
      : options_(options), change_(change), neighbour_radius_m_(neighbour_radius_m), calibration_(calibration) {}

  // A place gained keyframes or absorbed another: it is examined at the next Run.
  void MarkChanged(uint64_t place) { changed_.insert(place); }
  // Counts one placed keyframe; true once period_keyframes have been counted since the last Run.
  bool CountKeyframe() { return ++since_run_ >= options_.period_keyframes; }

  enum class Rule { kSliver, kTooFewKeyframes, kTooClose, kAlike };
  struct Merge {
    uint64_t source = 0;
    uint64_t target = 0;
    Rule rule = Rule::kTooFewKeyframes;
  };
  // The merge one place asks for, if any. A sliver (less than sliver_extent_m across, two or more
  // neighbours): into the surrounding place it resembles most, doorway or not (the nearest when
  // none can be compared). With fewer than min_keyframes: into the surrounding
  // place it resembles most (lowest P_change between its keyframes and that place's nearby
  // references; without require_same_scene, the one whose references come closest). Else with a
  // surrounding place whose centroid is closer than min_centroid_distance_m (and, with
  // require_same_scene, that it resembles): the smaller into the larger (ties: younger into older).
  // Places for which `occupied` is true (a robot is in them) are left alone.
  // Last, with affinity_threshold > 0: a place whose affinity with this one passes merges too
  // (hub_affinity_threshold between two hubs; at least min_affinity_to_within of their coherence).
  // Places `separated` calls apart (a doorway between them, departure §11) are never merged.
  std::optional<Merge> Examine(uint64_t place, const PlaceGraphBuilder& graph, const PlaceExtentIndex& index,
                               const KeyframeStore& store, const PlaceAffinity& affinity,
                               const std::function<bool(uint64_t)>& occupied,
                               const std::function<bool(uint64_t, uint64_t)>& separated = nullptr) const;

  // Examines every changed place (ascending ids), performing merges through `merge`, until none
  // is left; occupied places stay marked for the next Run.
  void Run(const PlaceGraphBuilder& graph, const PlaceExtentIndex& index, const KeyframeStore& store,
           const PlaceAffinity& affinity, const std::function<bool(uint64_t)>& occupied,
           const std::function<void(const Merge&)>& merge,
           const std::function<bool(uint64_t, uint64_t)>& separated = nullptr);

 private:
  struct Neighbour {
    double distance_m = 0.0;  // from the place's keyframes to its nearest reference, or centroids
    std::optional<double> p_change;  // the lowest P_change against its nearby references
  };
  std::map<uint64_t, Neighbour> Surrounding(uint64_t place, const PlaceGraphBuilder& graph,
                                            const PlaceExtentIndex& index, const KeyframeStore& store) const;
  bool Resembles(const Neighbour& n) const;
  // The affinity rule (departure §8) for places `a` and `b` with these numbers of neighbours.
  bool AffinityMerges(const PlaceAffinity& affinity, const PlaceGraphBuilder& graph, uint64_t a, uint64_t b,
                      size_t degree_a, size_t degree_b) const;
  static Merge SmallerIntoLarger(uint64_t a, uint64_t b, const PlaceGraphBuilder& graph, Rule rule);
  // `place` into the surrounding place of lowest `key` (nullopt: not a candidate), if any.
  static std::optional<Merge> Nearest(uint64_t place, const std::map<uint64_t, Neighbour>& around, Rule rule,
                                      const std::function<std::optional<double>(uint64_t, const Neighbour&)>& key);

  GlobalMergeOptions options_;
  ChangeOptions change_;
  double neighbour_radius_m_;
  const CovisibilityCalibration& calibration_;
  std::set<uint64_t> changed_;
  int since_run_ = 0;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_GLOBAL_MERGER_H_
