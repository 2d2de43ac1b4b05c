// Labelled laser scans for the junction classifier, drawn from seeded generated buildings:
// every junction type, heading noise, clutter, doors open and closed, several scanner models.
#ifndef PLACEGRAPH_CLIENT_SIM_JUNCTION_SCAN_SET_H_
#define PLACEGRAPH_CLIENT_SIM_JUNCTION_SCAN_SET_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "client/sim/building_generator.h"
#include "client/sim/junction_pose_sampler.h"
#include "client/sim/junction_truth.h"
#include "client/sim/laser_scanner.h"
#include "client/sim/scan_clutter.h"
#include "client/sim/scanner_models.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct JunctionScanSetOptions {
  uint64_t seed = 1;                     // same seed and options: the same scans
  int buildings = 12;                    // generated buildings (more are made while a class is short)
  int scans_per_class = 300;             // balanced: this many of each of NONE, END, T, L, CROSS
  double door_closed_probability = 0.3;  // per room: its doors closed (else open into the room, beside junctions too)
  double min_door_width_m = 0.7;         // each building's door width is uniform in [min, max]: narrower than
  double max_door_width_m = 1.1;         // ... JunctionTruth's min_passage_width_m, so a door is no outlet
  double min_corridor_width_m = 1.6;     // each building's corridor width is uniform in [min, max]
  double max_corridor_width_m = 3.0;
  double junction_share = 0.7;           // poses drawn at the generator's junctions; the rest anywhere in corridors
  JunctionPoseOptions poses;             // where robots stand and how they head
  ClutterOptions clutter;                // people and boxes in the scans
  JunctionTruthOptions truth;            // how the true type is read from the building
  std::vector<ScannerModel> scanners = StandardScannerModels();  // scans cycle through these
  BuildingOptions building;              // the base building; seed and corridor width vary per building

  // Names the broken rule (and the nested options'): buildings >= 1, scans_per_class >= 1,
  // probabilities in [0, 1], 0 < min width <= max width (corridors and doors), at least one scanner.
  Status Validate() const;
};

struct LabelledScan {
  core::Scan scan;
  core::JunctionType truth = core::JunctionType::kNone;
  std::string scanner;  // ScannerModel::name
  int building = 0;     // JunctionScanBuilding index it was taken in
};

inline constexpr int kJunctionScanClasses = 5;  // NONE, END, T, L, CROSS: the JunctionType values 0..4

// The class with most scans still wanted (`quota`) among those offered: NONE always, another
// when `centres` holds junctions of it. -1 when no class offered is wanted.
int MostWantedClass(const std::array<int, kJunctionScanClasses>& quota,
                    const std::array<std::vector<Eigen::Vector2d>, kJunctionScanClasses>& centres);

// Building `index` of the set: generated with a seed and corridor width drawn from the set's
// seed, some rooms' doors closed. The generator's errors.
Result<GeneratedBuilding> JunctionScanBuilding(const JunctionScanSetOptions& options, int index);

// One scan from `pose` with `model` (rays cast by `laser`, which must use model.scan), clutter
// drawn on `grid`, then the model's dropouts. The scan's pose is the true pose.
core::Scan TakeJunctionScan(const LaserScanner& laser, const ScannerModel& model, const OccupancyGrid& grid,
                            const ClutterOptions& clutter, const JunctionScanPose& pose, Rng& rng);

// Grouped by building; InvalidArgument for bad options, the generator's errors. A class the
// buildings do not offer often enough can end short of scans_per_class.
Result<std::vector<LabelledScan>> GenerateJunctionScanSet(const JunctionScanSetOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_JUNCTION_SCAN_SET_H_
