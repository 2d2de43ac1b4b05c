#include "service/mapping/st360/st360_options.h"

#include <limits>
#include <string>

namespace placegraph::mapping::st360 {
namespace {

Status Prefixed(const std::string& part, const Status& status) {
  if (status.ok()) return status;
  return InvalidArgument(part + "." + status.message());
}

constexpr options::EnumNames<ChangeOptions::ObjectRole, 2> kObjectRoles = {{
    {ChangeOptions::ObjectRole::kWeighted, "weighted"},
    {ChangeOptions::ObjectRole::kVetoOnly, "veto_only"},
}};
constexpr options::EnumNames<ChangeOptions::NoDetections, 2> kNoDetections = {{
    {ChangeOptions::NoDetections::kDropCue, "drop_cue"},
    {ChangeOptions::NoDetections::kZero, "zero"},
}};
constexpr options::EnumNames<Ablation, 4> kAblations = {{
    {Ablation::kNone, "none"},
    {Ablation::kNoObjects, "objects"},
    {Ablation::kNoCovisibility, "covisibility"},
    {Ablation::kNoMerging, "merge"},
}};

}  // namespace

Status SceneReferenceOptions::Validate() const {
  if (!(min_translation_m >= 0.0)) return InvalidArgument("min_translation_m must be >= 0");
  if (!(search_radius_m > min_translation_m)) {
    return InvalidArgument("search_radius_m must be > min_translation_m");
  }
  if (!(cell_size_m > 0.0)) return InvalidArgument("cell_size_m must be > 0");
  if (max_keyframes_per_cell < 1) return InvalidArgument("max_keyframes_per_cell must be >= 1");
  return Status::Ok();
}

Status ChangeOptions::Validate() const {
  if (!(th > 0.0 && th < 1.0)) return InvalidArgument("th must be in (0, 1)");
  if (!(change_threshold >= 0.0 && change_threshold <= 1.0)) {
    return InvalidArgument("change_threshold must be in [0, 1]");
  }
  if (!(min_confidence >= 0.0f && min_confidence <= 1.0f)) {
    return InvalidArgument("min_confidence must be in [0, 1]");
  }
  if (!(covisibility_weight >= 0.0 && covisibility_weight <= 1.0)) {
    return InvalidArgument("covisibility_weight must be in [0, 1]");
  }
  if (max_detection_wait_keyframes < 0) return InvalidArgument("max_detection_wait_keyframes must be >= 0");
  if (!use_covisibility && !use_objects) {
    return InvalidArgument("use_covisibility and use_objects must not both be false");
  }
  return Status::Ok();
}

Status CalibrationOptions::Validate() const {
  if (!(same_spot_m >= 0.0)) return InvalidArgument("same_spot_m must be >= 0");
  if (!(rate > 0.0 && rate <= 1.0)) return InvalidArgument("rate must be in (0, 1]");
  if (!(min_same_spot_ratio > 0.0 && min_same_spot_ratio <= 1.0)) {
    return InvalidArgument("min_same_spot_ratio must be in (0, 1]");
  }
  return Status::Ok();
}

Status TrackingLostOptions::Validate() const {
  if (!(new_place_distance_m >= 0.0)) return InvalidArgument("new_place_distance_m must be >= 0");
  return Status::Ok();
}

Status PlaceMatchOptions::Validate() const {
  if (!(search_radius_m > 0.0)) return InvalidArgument("search_radius_m must be > 0");
  if (!(cell_size_m > 0.0)) return InvalidArgument("cell_size_m must be > 0");
  if (references_per_cell < 1) return InvalidArgument("references_per_cell must be >= 1");
  if (max_entries_per_cell < 1) return InvalidArgument("max_entries_per_cell must be >= 1");
  if (max_candidate_places < 1) return InvalidArgument("max_candidate_places must be >= 1");
  if (max_references_per_place < 1) return InvalidArgument("max_references_per_place must be >= 1");
  if (!(join_threshold >= 0.0 && join_threshold <= 1.0)) return InvalidArgument("join_threshold must be in [0, 1]");
  if (!(switch_margin >= 0.0 && switch_margin <= 1.0)) return InvalidArgument("switch_margin must be in [0, 1]");
  return Status::Ok();
}

Status LocalConsistencyOptions::Validate() const {
  if (!(neighbour_radius_m > 0.0)) return InvalidArgument("neighbour_radius_m must be > 0");
  if (!(t > 0.0 && t <= 1.0)) return InvalidArgument("t must be in (0, 1]");
  if (min_vital_frames < 1) return InvalidArgument("min_vital_frames must be >= 1");
  if (max_neighbours < 1) return InvalidArgument("max_neighbours must be >= 1");
  if (max_place_keyframes < 1) return InvalidArgument("max_place_keyframes must be >= 1");
  if (!(cell_size_m > 0.0)) return InvalidArgument("cell_size_m must be > 0");
  if (max_keyframes_per_cell < 1) return InvalidArgument("max_keyframes_per_cell must be >= 1");
  return Status::Ok();
}

Status GlobalMergeOptions::Validate() const {
  if (min_keyframes < 0) return InvalidArgument("min_keyframes must be >= 0");
  if (!(min_centroid_distance_m >= 0.0)) return InvalidArgument("min_centroid_distance_m must be >= 0");
  if (!(sliver_extent_m >= 0.0)) return InvalidArgument("sliver_extent_m must be >= 0");
  if (period_keyframes < 1) return InvalidArgument("period_keyframes must be >= 1");
  if (!(affinity_threshold >= 0.0 && affinity_threshold <= 1.0)) {
    return InvalidArgument("affinity_threshold must be in [0, 1]");
  }
  if (!(affinity_radius_m > 0.0)) return InvalidArgument("affinity_radius_m must be > 0");
  if (affinity_min_pairs < 1) return InvalidArgument("affinity_min_pairs must be >= 1");
  if (!(hub_affinity_threshold >= 0.0 && hub_affinity_threshold <= 1.0)) {
    return InvalidArgument("hub_affinity_threshold must be in [0, 1]");
  }
  if (hub_min_neighbours < 1) return InvalidArgument("hub_min_neighbours must be >= 1");
  if (!(min_affinity_to_within >= 0.0 && min_affinity_to_within <= 1.0)) {
    return InvalidArgument("min_affinity_to_within must be in [0, 1]");
  }
  if (network_min_keyframes < 0) return InvalidArgument("network_min_keyframes must be >= 0");
  if (network_min_neighbours < 1) return InvalidArgument("network_min_neighbours must be >= 1");
  if (network_joiner_min_keyframes < 0) return InvalidArgument("network_joiner_min_keyframes must be >= 0");
  if (parked_after_keyframes < 0) return InvalidArgument("parked_after_keyframes must be >= 0");
  return Status::Ok();
}

Status LoopClosureMergeOptions::Validate() const {
  if (!(max_p_change >= 0.0 && max_p_change <= 1.0)) return InvalidArgument("max_p_change must be in [0, 1]");
  return Status::Ok();
}

const options::OptionTable<SceneReferenceOptions>& SceneReferenceOptionTable() {
  using O = SceneReferenceOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("min_translation_m", &O::min_translation_m, "Algorithm 1: the reference is at least this far (paper: 1)"),
      Field("search_radius_m", &O::search_radius_m, "the robot's keyframes within this radius are searched"),
      Field("cell_size_m", &O::cell_size_m, "side of the grid cells the search reads"),
      Field("max_keyframes_per_cell", &O::max_keyframes_per_cell, "per robot; the oldest leave a full cell first"),
  };
  return table;
}

const options::OptionTable<ChangeOptions>& ChangeOptionTable() {
  using O = ChangeOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("use_covisibility", &O::use_covisibility, "false: the w/o co-visibility ablation, P_change = P_Ob"),
      Field("use_objects", &O::use_objects, "false: the w/o object detection ablation, P_change = P_Co"),
      Field("th", &O::th, "Eq. 5: a class is present when its count exceeds th, in (0, 1)"),
      Field("change_threshold", &O::change_threshold, "Eq. 6: a new place when P_change exceeds it (paper: 0.5)"),
      Field("min_confidence", &O::min_confidence, "detections below this confidence are not counted"),
      Field("covisibility_weight", &O::covisibility_weight, "w in P_change = w P_Co + (1 - w) P_Ob (paper: 0.5)"),
      options::ChoiceField("object_role", &O::object_role, options::EnumChoices(kObjectRoles),
                           [](std::string_view name) { return options::ParseEnum(kObjectRoles, name); },
                           "veto_only: objects only lower P_change below P_Co; weighted: Eq. 6 as written"),
      options::ChoiceField("both_empty", &O::both_empty, options::EnumChoices(kNoDetections),
                           [](std::string_view name) { return options::ParseEnum(kNoDetections, name); },
                           "neither frame has detections: drop_cue (P_Co alone) or zero (P_Ob = 0)"),
      Field("one_empty_is_change", &O::one_empty_is_change, "one frame has detections: P_Ob = 1 (true) or no cue"),
      Field("max_detection_wait_keyframes", &O::max_detection_wait_keyframes,
            "a decision waits this many later keyframes for late detections; 0: at once"),
  };
  return table;
}

const options::OptionTable<CalibrationOptions>& CalibrationOptionTable() {
  using O = CalibrationOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "divide R_Co by the ratio keyframes on one spot share (departure 9)"),
      Field("same_spot_m", &O::same_spot_m, "consecutive keyframes this close were taken on the spot"),
      Field("rate", &O::rate, "weight of each new same-spot ratio in the running estimate"),
      Field("min_same_spot_ratio", &O::min_same_spot_ratio, "the estimate is never taken below this"),
  };
  return table;
}

const options::OptionTable<TrackingLostOptions>& TrackingLostOptionTable() {
  using O = TrackingLostOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("new_place_distance_m", &O::new_place_distance_m,
            "on resume, a new place when this far from the reference before the loss"),
      Field("join_known_place", &O::join_known_place, "before that, join a known place there (departure 4)"),
  };
  return table;
}

const options::OptionTable<PlaceMatchOptions>& PlaceMatchOptionTable() {
  using O = PlaceMatchOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "compare a changed keyframe with nearby places of every robot"),
      Field("search_radius_m", &O::search_radius_m, "places with a reference keyframe this close are candidates"),
      Field("cell_size_m", &O::cell_size_m, "side of the cells of the place index"),
      Field("references_per_cell", &O::references_per_cell, "reference keyframes a place keeps per cell"),
      Field("max_entries_per_cell", &O::max_entries_per_cell, "all places together; a full cell takes no more"),
      Field("max_candidate_places", &O::max_candidate_places, "nearest places compared"),
      Field("max_references_per_place", &O::max_references_per_place, "nearest references of each compared"),
      Field("join_threshold", &O::join_threshold, "a known place is joined at P_change at most this"),
      Field("switch_margin", &O::switch_margin,
            "join a known place resembling the keyframe better by this margin; 0: off"),
  };
  return table;
}

const options::OptionTable<LocalConsistencyOptions>& LocalConsistencyOptionTable() {
  using O = LocalConsistencyOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "local consistency filtering (III-F 1)"),
      Field("neighbour_radius_m", &O::neighbour_radius_m, "the surrounding frames: any robot's keyframes this close"),
      Field("t", &O::t, "a vital frame shares a co-visibility ratio R_Co >= t"),
      Field("min_vital_frames", &O::min_vital_frames, "fewer vital frames start no correction"),
      Field("max_neighbours", &O::max_neighbours, "nearest surrounding frames examined"),
      Field("max_place_keyframes", &O::max_place_keyframes, "only a place this young is re-assigned (departure 6)"),
      Field("skip_own_recent", &O::skip_own_recent, "the robot's keyframes newer than its reference do not vote"),
      Field("cell_size_m", &O::cell_size_m, "grid of keyframes the neighbours come from"),
      Field("max_keyframes_per_cell", &O::max_keyframes_per_cell, "all robots; the oldest leave a full cell first"),
  };
  return table;
}

const options::OptionTable<GlobalMergeOptions>& GlobalMergeOptionTable() {
  using O = GlobalMergeOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "global merge (III-F 2)"),
      Field("min_keyframes", &O::min_keyframes, "a place no robot is in with fewer keyframes is merged"),
      Field("min_centroid_distance_m", &O::min_centroid_distance_m, "a place this close to a neighbour's is merged"),
      Field("period_keyframes", &O::period_keyframes, "run over the places changed since, every this many keyframes"),
      Field("require_same_scene", &O::require_same_scene, "join only a neighbour passing the change test (departure 7)"),
      Field("affinity_threshold", &O::affinity_threshold, "mean R_Co where two places meet to merge them; 0: off"),
      Field("affinity_radius_m", &O::affinity_radius_m, "keyframes this close form an affinity pair"),
      Field("affinity_min_pairs", &O::affinity_min_pairs, "fewest affinity pairs averaged"),
      Field("protect_dead_ends", &O::protect_dead_ends, "a dead end never merges by affinity into a hub"),
      Field("hub_affinity_threshold", &O::hub_affinity_threshold,
            "affinity threshold between two hubs; 0: affinity_threshold"),
      Field("hub_min_neighbours", &O::hub_min_neighbours, "a hub has at least this many neighbours"),
      Field("min_affinity_to_within", &O::min_affinity_to_within,
            "pairs must share this fraction of the less coherent place's own; 0: off"),
      Field("network_min_keyframes", &O::network_min_keyframes, "a corridor-network piece is this large; 0: off"),
      Field("network_min_neighbours", &O::network_min_neighbours, "... and this connected"),
      Field("network_joiner_min_keyframes", &O::network_joiner_min_keyframes,
            "a hub this large joins a larger network piece; 0: both must be pieces"),
      Field("sliver_extent_m", &O::sliver_extent_m, "a place less across with two neighbours is a sliver; 0: off"),
      Field("parked_after_keyframes", &O::parked_after_keyframes,
            "a robot's place is settled after this many fleet keyframes; 0: never"),
  };
  return table;
}

const options::OptionTable<LoopClosureMergeOptions>& LoopClosureMergeOptionTable() {
  using O = LoopClosureMergeOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "loop-closure merge (III-F 3)"),
      Field("max_p_change", &O::max_p_change, "merge only at P_change at most this (departure 5); 1: always"),
  };
  return table;
}

const options::OptionTable<St360Options>& St360OptionTable() {
  using O = St360Options;
  static const options::OptionTable<O> table = [] {
    options::OptionTable<O> t = {
        options::Field("release_landmarks", &O::release_landmarks,
                       "free the landmark ids of keyframes no grid holds; false: keep all"),
    };
    options::AddPart(t, "scene_reference", &O::scene_reference, SceneReferenceOptionTable());
    options::AddPart(t, "change", &O::change, ChangeOptionTable());
    options::AddPart(t, "calibration", &O::calibration, CalibrationOptionTable());
    options::AddPart(t, "tracking_lost", &O::tracking_lost, TrackingLostOptionTable());
    options::AddPart(t, "place_match", &O::place_match, PlaceMatchOptionTable());
    options::AddPart(t, "local_consistency", &O::local_consistency, LocalConsistencyOptionTable());
    options::AddPart(t, "global_merge", &O::global_merge, GlobalMergeOptionTable());
    options::AddPart(t, "loop_closure", &O::loop_closure, LoopClosureMergeOptionTable());
    options::AddPart(t, "doorway", &O::doorway, DoorwayOptionTable());
    return t;
  }();
  return table;
}

St360Options St360Options::Paper() {
  St360Options o;
  o.scene_reference.min_translation_m = 1.0;
  o.change.change_threshold = 0.5;
  o.change.covisibility_weight = 0.5;
  o.change.object_role = ChangeOptions::ObjectRole::kWeighted;
  o.calibration.enabled = false;
  o.tracking_lost.join_known_place = false;
  o.place_match.enabled = false;
  o.place_match.switch_margin = 0.0;
  o.local_consistency.enabled = true;
  o.local_consistency.max_place_keyframes = std::numeric_limits<int>::max();
  o.local_consistency.skip_own_recent = false;
  o.global_merge.require_same_scene = false;
  o.global_merge.affinity_threshold = 0.0;
  o.global_merge.hub_affinity_threshold = 0.0;
  o.global_merge.min_affinity_to_within = 0.0;
  o.global_merge.network_min_keyframes = 0;
  o.global_merge.network_joiner_min_keyframes = 0;
  o.global_merge.sliver_extent_m = 0.0;
  o.loop_closure.max_p_change = 1.0;
  o.doorway.enabled = false;
  return o;
}

Status St360Options::Validate() const {
  if (Status s = Prefixed("scene_reference", scene_reference.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("change", change.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("calibration", calibration.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("tracking_lost", tracking_lost.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("place_match", place_match.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("local_consistency", local_consistency.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("global_merge", global_merge.Validate()); !s.ok()) return s;
  if (Status s = Prefixed("loop_closure", loop_closure.Validate()); !s.ok()) return s;
  return Prefixed("doorway", doorway.Validate());
}

St360Options WithAblation(St360Options options, Ablation ablation) {
  switch (ablation) {
    case Ablation::kNone:
      break;
    case Ablation::kNoObjects:
      options.change.use_objects = false;
      options.change.use_covisibility = true;
      break;
    case Ablation::kNoCovisibility:
      options.change.use_covisibility = false;
      options.change.use_objects = true;
      break;
    case Ablation::kNoMerging:
      // The culling of §III-F is the paper's "online merging module": all three steps go.
      options.local_consistency.enabled = false;
      options.global_merge.enabled = false;
      options.loop_closure.enabled = false;
      break;
  }
  return options;
}

std::string_view AblationName(Ablation ablation) { return options::EnumName(kAblations, ablation); }

std::optional<Ablation> ParseAblation(std::string_view name) { return options::ParseEnum(kAblations, name); }

std::vector<std::string> AblationNames() { return options::EnumChoices(kAblations); }

}  // namespace placegraph::mapping::st360
