#include "service/mapping/st360/st360_options.h"

#include <limits>
#include <string>

namespace placegraph::mapping::st360 {
namespace {

Status Prefixed(const std::string& part, const Status& status) {
  if (status.ok()) return status;
  return InvalidArgument(part + ": " + status.message());
}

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
    return InvalidArgument("at least one of use_covisibility and use_objects must be true");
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

}  // namespace placegraph::mapping::st360
