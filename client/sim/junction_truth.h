// Ground-truth junction type at a pose, from the grid's geometry: count the corridor outlets
// around it (NONE / END / T / L / CROSS as in the laser paper). SimulateRun labels keyframes with it.
#ifndef PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_
#define PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_

#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"
#include "client/sim/room_labels.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct JunctionTruthOptions {
  double centre_search_m = 2.0;    // the probe starts from the corridor's middle this close to the pose
  double probe_radius_m = 2.0;     // a direction is open when free corridor reaches R = the larger of
  double probe_width_factor = 1.1;  // ... this and this times the corridor's width at the probe, ...
  double outlet_depth_factor = 1.75;  // ... and an open sector is an outlet when a ray of it reaches this x R
  int num_rays = 72;               // directions probed all round
  double min_outlet_deg = 15.0;    // narrower open sectors are not outlets
  double straight_tolerance_deg = 20.0;  // two outlets with rays this close to opposite make a straight corridor
  double min_passage_width_m = 1.2;  // outside corridor cells rays cross only free space this wide (a room's door is narrower)
  double corridor_door_m = 0.5;    // ... or at most this much narrower free space between two corridor cells (a door across the corridor)

  // Names the broken rule: radius and width factor > 0, depth factor >= 1, search >= 0,
  // rays >= 8, angles in (0, 180), passage width and corridor door >= 0.
  Status Validate() const;
};

// What JunctionTruth::Probe found around a pose: the type and where its outlets lead.
struct JunctionProbe {
  core::JunctionType type = core::JunctionType::kNone;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // where the probe started (ProbeOrigin)
  std::vector<double> outlet_directions_rad;         // world direction of each outlet's deep rays (mean)
};

class JunctionTruth {
 public:
  // Keeps references to `grid` and `labels` (which must outlive it) and computes the wall
  // distance once. `corridor_labels` lists the rooms that are corridors. Options must be valid.
  JunctionTruth(const OccupancyGrid& grid, const RoomLabelImage& labels, const std::vector<uint32_t>& corridor_labels,
                const JunctionTruthOptions& options);

  // The junction type at `position` in room `room_label`: NONE unless the room is a corridor.
  //
  // The rule is what the corridor geometry around the robot shows to a 2D scanner, whatever
  // the segmentation calls the space: an outlet is a free direction that carries on as a
  // corridor-wide passage beyond the probe. So rays cross free cells of corridors and any other
  // free space at least min_passage_width_m wide (every free chord through the cell, in 8
  // directions, at least that long: a door's cells have a short chord along its wall line),
  // whatever room or door line it is labelled: a corridor the segmentation cuts into pieces at a door line or a room boundary
  // carries on, a wide opening into a hall is an outlet, and a door into a room (narrower than
  // min_passage_width_m) is no outlet.
  //
  // The probe starts from the free corridor cell within centre_search_m that maximises
  // wall distance minus half the offset (the middle of the corridor, not the robot's lane, so
  // a robot hugging the inner wall of a corner still stands in an L); the probe radius grows
  // with the corridor's width there, so wide corridors read like narrow ones.
  // Outlets: 1 -> END, 2 -> NONE if a deep ray of one is within straight_tolerance_deg of
  // opposite a deep ray of the other, else L; 3 -> T, 4+ -> CROSS; none, or one wider than 270° -> NONE.
  core::JunctionType At(uint32_t room_label, const Eigen::Vector2d& position) const;

  // At's type with the probe origin and the outlets it counted (none outside corridors);
  // the junction scan sampler heads robots into a junction along one of them.
  JunctionProbe Probe(uint32_t room_label, const Eigen::Vector2d& position) const;

  // Where the probe starts for a pose (see At).
  Eigen::Vector2d ProbeOrigin(const Eigen::Vector2d& position) const;

 private:
  struct OutletSector {
    int first;  // ray index, possibly negative (wrapped)
    int count;
  };
  // The type the outlets make (see At); `deep` per ray of the probe, `ray_deg` apart.
  core::JunctionType OutletType(const std::vector<OutletSector>& outlets, const std::vector<bool>& deep,
                                double ray_deg) const;
  // Free and in a corridor, or free in a passage at least min_passage_width_m wide (see At).
  bool Passable(CellIndex c) const;
  // Labelled a corridor (free or not).
  bool InCorridorLabel(CellIndex c) const;
  // Every free chord through `c` (8 directions) at least min_passage_width_m long.
  bool InWidePassage(CellIndex c) const;
  // Free and in a corridor or on an unlabelled cell (where the probe may start).
  bool InCorridor(CellIndex c) const;
  double Reach(const Eigen::Vector2d& p, double angle, double limit) const;

  const OccupancyGrid& grid_;
  const RoomLabelImage& labels_;
  JunctionTruthOptions options_;
  std::vector<float> wall_distance_;
  std::vector<uint8_t> is_corridor_;  // by label
  std::vector<uint8_t> is_wide_;      // per cell: free and InWidePassage (computed once)
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_
