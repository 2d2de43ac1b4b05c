// Every parameter of the 360ST-Mapping place segmenter, named after the paper's symbols where it
// has one. The factory, the daemon's config and placegraph-eval's ablations fill it.
// Defaults are ours (measured, DEPARTURES.md); St360Options::Paper() is the paper as written.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_OPTIONS_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "service/core/status.h"
#include "service/mapping/st360/doorway_detector.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::st360 {

// Algorithm 1 (§III-A).
struct SceneReferenceOptions {
  // D(KF_t-i, KF_t) > 1: the reference is at least this far away. Departure §10: 1.5 m; a reference
  // 1 m back slides along with the robot through a wide opening and never sees the change.
  double min_translation_m = 1.5;
  // Departure §1: Algorithm 1 scans all past keyframes; we scan the robot's keyframes within this
  // radius (a spatial grid), so the cost does not grow with the map.
  double search_radius_m = 2.5;
  double cell_size_m = 1.0;        // side of the grid cells the search reads
  int max_keyframes_per_cell = 8;  // per robot; the oldest leave a full cell first

  // Names the broken rule: translation >= 0, radius > translation, cell > 0, capacity >= 1.
  Status Validate() const;
  bool operator==(const SceneReferenceOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<SceneReferenceOptions>& SceneReferenceOptionTable();

// Eq. 1-6 (§III-B..D), and which cues are used (the ablation switches of Table I).
struct ChangeOptions {
  bool use_covisibility = true;  // false: the "w/o co-visibility" ablation, P_change = P_Ob
  bool use_objects = true;       // false: the "w/o object detection" ablation, P_change = P_Co
  double th = 0.5;               // Eq. 5: a class is present when its count exceeds th, in (0, 1)
  // Eq. 6: a new place when P_change exceeds it. Departure §10: 0.4 (the paper: 0.5); rooms
  // joined by wide openings share many landmarks, and the affinity merge (§8) takes back the
  // extra corridor pieces a lower threshold makes.
  double change_threshold = 0.4;
  float min_confidence = 0.0f;   // detections below this confidence are not counted
  // Departure §3: Eq. 6 weighs both cues 1/2; we use P_change = w P_Co + (1 - w) P_Ob with
  // w = 0.85, and let the object cue only lower P_change below P_Co (kVetoOnly): with a 90° camera
  // two views of one room rarely share classes, so P_Ob = 1 there is noise, not a change.
  double covisibility_weight = 0.85;
  enum class ObjectRole { kWeighted, kVetoOnly };
  ObjectRole object_role = ObjectRole::kVetoOnly;  // kWeighted: Eq. 6 as written
  // The rule for frames without detections (none seen, or none sent): when neither frame has any,
  // the object cue is left out (kDropCue: P_change is P_Co alone) or counts as no difference
  // (kZero: P_Ob = 0). When exactly one has some, Eq. 3-5 give P_Ob = 1 (true) or the cue is left
  // out (false).
  enum class NoDetections { kDropCue, kZero };
  NoDetections both_empty = NoDetections::kDropCue;
  bool one_empty_is_change = true;
  // Departure §2: a keyframe's decision waits for its DetectionSet (which may come late) for at
  // most this many later keyframes of its robot; 0 decides at once.
  int max_detection_wait_keyframes = 3;

  // Names the broken rule: th in (0, 1), threshold, weight and confidence in [0, 1], wait >= 0,
  // at least one cue used.
  Status Validate() const;
  bool operator==(const ChangeOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<ChangeOptions>& ChangeOptionTable();

// Departure §9: landmark trackers miss landmarks; R_Co is divided by the ratio two keyframes taken
// on the spot share (learned online), so the thresholds mean the same with a lossy tracker; and a
// keyframe taken on the spot of its robot's previous one keeps its place (turning changes no room).
struct CalibrationOptions {
  bool enabled = true;
  double same_spot_m = 0.15;  // consecutive keyframes of a robot this close were taken on the spot
  double rate = 0.05;         // weight of each new same-spot ratio in the running estimate (at
                              // least 1/n for the n-th, so the first ones average)
  double min_same_spot_ratio = 0.3;  // the estimate is never taken below this

  // Names the broken rule: distance >= 0, rate in (0, 1], minimum in (0, 1].
  Status Validate() const;
  bool operator==(const CalibrationOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<CalibrationOptions>& CalibrationOptionTable();

// §III-E.
struct TrackingLostOptions {
  // On resume, a new place (no edge) when the keyframe is farther than this from the scene
  // reference the robot had before it was lost.
  double new_place_distance_m = 3.0;
  // Departure §4: before creating that place, look for a known place here (as a keyframe of
  // another robot would) and join it, still without an edge.
  bool join_known_place = true;

  // Names the broken rule: distance >= 0.
  Status Validate() const;
  bool operator==(const TrackingLostOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<TrackingLostOptions>& TrackingLostOptionTable();

// Many robots, one map (DESIGN.md; departure §4): a keyframe that changed scene is compared with
// the reference keyframes of nearby places of every robot before a new place is made.
struct PlaceMatchOptions {
  bool enabled = true;           // false: the paper's single-robot behaviour
  double search_radius_m = 2.5;  // places with a reference keyframe this close are candidates
  double cell_size_m = 1.5;      // side of the cells of the place index
  int references_per_cell = 2;   // reference keyframes a place keeps per cell
  int max_entries_per_cell = 16;  // all places together; a full cell takes no more
  int max_candidate_places = 4;  // nearest places compared
  int max_references_per_place = 4;  // nearest references of each compared
  // A known place is joined when P_change against one of its references is at most this: the
  // change test's own bar (ChangeOptions::change_threshold, §10), so what does not count as a
  // change against the scene reference does not count as one against a known place either.
  double join_threshold = 0.4;
  // With no change against the scene reference, a nearby known place whose references resemble
  // the keyframe better by this margin (in P_change) than both the scene reference and the
  // current place's own references is joined anyway: the change test missed a boundary into a
  // place already mapped. 0: off.
  double switch_margin = 0.2;

  // Names the broken rule: radius > 0, cell > 0, counts >= 1, thresholds in [0, 1].
  Status Validate() const;
  bool operator==(const PlaceMatchOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<PlaceMatchOptions>& PlaceMatchOptionTable();

// §III-F 1): local consistency filtering.
struct LocalConsistencyOptions {
  bool enabled = true;
  double neighbour_radius_m = 2.0;  // the "surrounding frames": any robot's keyframes this close
  double t = 0.8;                   // a vital frame shares a co-visibility ratio R_Co >= t
  int min_vital_frames = 3;         // "a large number": fewer vital frames start no correction
  int max_neighbours = 32;          // nearest surrounding frames examined
  // Departure §6: only a place this young (in keyframes) is re-assigned, as the paper's redundant
  // nodes are made "in some frames"; an established room is never dissolved by a vote at its
  // doorway (and only into a larger place).
  int max_place_keyframes = 5;
  // The robot's own keyframes newer than its scene reference do not vote: they always share
  // landmarks with it (Algorithm 1 skips them for that reason) and vote for where it came from.
  bool skip_own_recent = true;
  double cell_size_m = 1.0;         // grid of keyframes the neighbours come from
  int max_keyframes_per_cell = 8;   // all robots; the oldest leave a full cell first

  // Names the broken rule: radius > 0, t in (0, 1], counts >= 1, cell > 0.
  Status Validate() const;
  bool operator==(const LocalConsistencyOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<LocalConsistencyOptions>& LocalConsistencyOptionTable();

// §III-F 2): global merge.
struct GlobalMergeOptions {
  bool enabled = true;
  int min_keyframes = 3;            // a place no robot is in with fewer keyframes is merged
  double min_centroid_distance_m = 1.5;  // a place whose centroid is this close to a neighbour's
  int period_keyframes = 20;        // run over the places changed since, every this many keyframes
  // Departure §7: a place joins a neighbour only when some of its keyframes pass the change test
  // (Eq. 6) against the neighbour's nearby reference keyframes, so a room visited briefly is not
  // dissolved into the corridor outside. false: the paper's rule (the nearest place).
  bool require_same_scene = true;
  // Departure §8: two places whose keyframes standing within affinity_radius_m of each other
  // share, on average over at least affinity_min_pairs such pairs, a co-visibility ratio of
  // affinity_threshold or more look like one place where they meet (a corridor the first robot
  // split at a corner) and merge, the smaller into the larger; 0: off.
  double affinity_threshold = 0.55;
  double affinity_radius_m = 1.75;
  int affinity_min_pairs = 6;
  // A dead end (one neighbour: "a place with only one entrance and exit", a node by the paper's
  // own criteria, §IV-B 2) is never merged by affinity with a place of more than two neighbours.
  bool protect_dead_ends = true;
  // Departure §8: two hubs (both with at least hub_min_neighbours neighbours: corridor pieces
  // with doors off them) merge by affinity from hub_affinity_threshold on: a corridor network
  // split at corners is one place, and turning a corner shares fewer landmarks than walking a
  // straight stretch. 0: affinity_threshold for them too.
  double hub_affinity_threshold = 0.4;
  int hub_min_neighbours = 3;
  // Departure §8: two places merge by affinity only when their pairs share at least this fraction
  // of what the pairs within the less coherent of the two share: a room seen through a wide
  // opening is alike where it meets the corridor, but less so than inside itself. 0: off.
  double min_affinity_to_within = 0.7;
  // Departure §8: two hubs both this large (keyframes) and this connected (neighbours) are pieces
  // of the corridor network every robot walks through, not rooms; they merge from
  // hub_affinity_threshold without the coherence rule. 0: off.
  int network_min_keyframes = 150;
  int network_min_neighbours = 5;
  // Departure §8: a hub of at least this many keyframes joins a network piece larger than itself
  // the same way: a piece of the corridor that has not met five places of its own yet (a robot
  // began there, or the corridor was split before it was walked). 0: both must be network pieces.
  int network_joiner_min_keyframes = 20;
  // Departure §12: a place less than sliver_extent_m across (its extent's diagonal) with two or
  // more neighbours is a sliver at a doorway, where robots turn and wait, not a room: it joins the
  // surrounding place it resembles most, whether a doorway lies between them or not. 0: off.
  double sliver_extent_m = 0.75;
  // Not in the paper: a place a robot is in is left alone (it is still growing), unless the rest of
  // the fleet added this many keyframes since the robot's newest: it parked or left, and its place
  // is as settled as any. Counted in keyframes, not time, as robots' clocks need not agree.
  // 0: a robot holds its place for good.
  int parked_after_keyframes = 100;

  // Names the broken rule: min_keyframes >= 0, distance and sliver extent >= 0, period >= 1, affinity thresholds
  // and the fraction in [0, 1], radius > 0, pairs, hub and network neighbours >= 1, network
  // and parked-after keyframes >= 0.
  Status Validate() const;
  bool operator==(const GlobalMergeOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<GlobalMergeOptions>& GlobalMergeOptionTable();

// §III-F 3): loop-closure merge.
struct LoopClosureMergeOptions {
  bool enabled = true;
  // Departure §5: merge only when P_change (Eq. 6) between the two keyframes is at most this, so
  // a closure near a door line does not fuse room and corridor; 1: always, as the paper.
  double max_p_change = 0.2;

  // Names the broken rule: max_p_change in [0, 1].
  Status Validate() const;
  bool operator==(const LoopClosureMergeOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<LoopClosureMergeOptions>& LoopClosureMergeOptionTable();

struct St360Options {
  SceneReferenceOptions scene_reference;
  ChangeOptions change;
  CalibrationOptions calibration;
  TrackingLostOptions tracking_lost;
  PlaceMatchOptions place_match;
  LocalConsistencyOptions local_consistency;
  GlobalMergeOptions global_merge;
  LoopClosureMergeOptions loop_closure;
  DoorwayOptions doorway;  // departure §11: laser scans show doorways
  // A keyframe no grid or index holds any more is never a reference, a vital frame or an affinity
  // pair again: its landmark ids are freed so memory does not grow with every keyframe kept.
  // Culling then skips it, and a loop closure naming it merges nothing. false: keep them all.
  bool release_landmarks = true;

  // The paper as written, every departure off (for comparison: placegraph-eval, tests). What the
  // paper leaves open keeps our value: t, the culling sizes, the tracking-lost distance, and the
  // rule for frames without detections.
  static St360Options Paper();

  // The first broken rule of any part, prefixed with the part's name and a dot
  // ("change.th must be in (0, 1)"): the broken member's path.
  Status Validate() const;
  bool operator==(const St360Options&) const = default;
};
// Every member by its path ("release_landmarks", "change.th"), with a comment: the tables of the
// parts above, prefixed with the member that holds each.
const options::OptionTable<St360Options>& St360OptionTable();

// The paper's ablations (Table I): the options with one part switched off. The daemon's and
// placegraph-eval's --ablate take the names.
enum class Ablation { kNone = 0, kNoObjects, kNoCovisibility, kNoMerging };
St360Options WithAblation(St360Options options, Ablation ablation);

// "none", "objects", "covisibility", "merge": the --ablate values, in enum order.
std::string_view AblationName(Ablation ablation);
std::optional<Ablation> ParseAblation(std::string_view name);
std::vector<std::string> AblationNames();

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_OPTIONS_H_
