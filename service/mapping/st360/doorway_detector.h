// Whether a robot's step between two keyframes passed through a doorway, read from the laser scan
// taken at the first: a narrow gap the step passes through that opens up past it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_DETECTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_DETECTOR_H_

#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::st360 {

// Not in the paper (departure §11): 360ST-Mapping sees rooms only through landmarks; a door is
// where the walls on both sides of the path come close and then fall away.
struct DoorwayOptions {
  bool enabled = true;           // false: scans are ignored, as in the paper
  double max_width_m = 1.3;      // a doorway is a gap between two obstacles at most this wide
  // Past the gap, from open_from_m to open_to_m along its normal, no obstacle lies within the
  // gap's width plus open_margin_m on each side: it opens up, where a narrow corridor goes on.
  double open_from_m = 0.3;
  double open_to_m = 0.9;
  double open_margin_m = 0.3;
  // A door in a room's corner opens on one side only: the room's wall runs on flush with one jamb.
  // So only obstacles past the gap on both sides, within jamb_inset_m inside the jambs or beyond,
  // make a narrow corridor going on. false: the whole band past the gap must be clear.
  bool corner_doors = true;
  double jamb_inset_m = 0.15;
  // A narrow corridor passing a side opening opens on one side too, but its wall comes back: past
  // the band, up to corridor_resume_m from the gap, obstacles on the open side's jamb line (within
  // corridor_line_m of it) spanning corridor_wall_m or more along the path mean a corridor goes
  // on, not a room. 0: a corner door needs only the one open side.
  double corridor_resume_m = 2.0;
  double corridor_line_m = 0.15;
  double corridor_wall_m = 0.3;
  double slack_m = 0.1;          // the gap may lie this far before or after the step
  // How the segmenter uses it. Two places a robot changed between through a doorway this many
  // times are never merged; 0: doorways keep nothing apart.
  int separating_crossings = 1;
  // Eq. 6 fires a step or two off the door, before or after it: a passage through a doorway
  // (doorway steps each within settle_keyframes of the last, and within same_doorway_m of the
  // first: steps' midpoints) leads from the place the robot was in lookback_keyframes keyframes
  // before its first step to the place it is in settle_keyframes keyframes after its last (or at
  // the next doorway), so a sliver placed at the door itself separates nothing.
  int settle_keyframes = 4;
  int lookback_keyframes = 2;
  double same_doorway_m = 1.5;
  // An excursion: a passage that changed no place, then one back out through the same doorway
  // with the robot in that place all along. Its keyframes in between, when at least
  // excursion_min_keyframes and at most excursion_max_keyframes, were a room the change test
  // missed and become a place.
  bool excursions = true;
  int excursion_min_keyframes = 3;
  int excursion_max_keyframes = 200;
  // On a step through a doorway Eq. 6 also fires above this P_change, into a place other than the
  // one left (0: every doorway step changes place). 1: only ChangeOptions::change_threshold.
  double change_threshold = 1.0;

  // Names the broken rule: width > 0, 0 < open_from <= open_to, margin, inset, corridor resume
  // (0 or > open_to), line and wall >= 0, slack, crossings
  // and same-doorway distance >= 0, settle, lookback and excursion keyframes >= 1 (min <= max), change
  // threshold in [0, 1].
  Status Validate() const;
  bool operator==(const DoorwayOptions&) const = default;
};
// Every member under its own name, with a comment (the daemon's config keys, --print-config).
const options::OptionTable<DoorwayOptions>& DoorwayOptionTable();

// A scan's obstacle points in the map frame (beams at range_max are not obstacles).
struct ScanPoints {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> points;
};
ScanPoints ToScanPoints(const core::Scan& scan);

// True when the straight step from scan.origin to `to` crosses a doorway the scan saw.
bool CrossesDoorway(const ScanPoints& scan, const Eigen::Vector2d& to, const DoorwayOptions& options);

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_DETECTOR_H_
