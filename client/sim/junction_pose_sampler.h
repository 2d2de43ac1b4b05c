// Poses of a robot driving into a junction along one of its corridors, with the true junction
// type there: how junction scans are sampled for training (generated buildings) and evaluation.
#ifndef PLACEGRAPH_CLIENT_SIM_JUNCTION_POSE_SAMPLER_H_
#define PLACEGRAPH_CLIENT_SIM_JUNCTION_POSE_SAMPLER_H_

#include <optional>
#include <vector>

#include "client/sim/junction_truth.h"
#include "client/sim/occupancy_grid.h"
#include "client/sim/rng.h"
#include "client/sim/room_labels.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct JunctionPoseOptions {
  double before_centre_m = 2.5;    // a pose lies up to this far before the probed centre, along its heading ...
  double after_centre_m = 0.0;     // ... to this far past it (past the centre, side outlets leave a -90°..90° sector)
  double lateral_m = 0.3;          // uniform offset either side of the corridor's middle line
  double heading_noise_deg = 6.0;  // std dev of the heading about the corridor's direction
  double min_wall_distance_m = 0.3;  // a robot's body: poses closer to a wall are not drawn
  double arrival_tolerance_deg = 30.0;  // the pose's own junction must have an outlet this close behind it

  // Names the broken rule: distances >= 0, min_wall_distance > 0, noise >= 0, tolerance in (0, 180].
  Status Validate() const;
};

struct JunctionScanPose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  core::JunctionType truth = core::JunctionType::kNone;  // JunctionTruth::At the pose
};

class JunctionPoseSampler {
 public:
  // Keeps references to all three, which must outlive it. Options must be valid.
  JunctionPoseSampler(const OccupancyGrid& grid, const RoomLabelImage& labels, const JunctionTruth& truth,
                      const JunctionPoseOptions& options);

  // Probes the corridor near `near` (JunctionTruth::Probe), picks one of its outlets and draws
  // a robot coming in through it: heading from the outlet towards the centre (with noise),
  // position along that line before (or a little past) the centre, offset sideways. The pose's
  // truth is the type at the drawn position (NONE when it lies too far out). The pose must be
  // arriving at the junction it stands in too: that junction's probe has an outlet within
  // arrival_tolerance_deg behind the heading and the pose is not past its centre (a robot
  // leaving a junction sees none of it in front). nullopt when `near` is in no corridor, or the
  // drawn pose is not free, too near a wall, or not arriving.
  std::optional<JunctionScanPose> Sample(const Eigen::Vector2d& near, Rng& rng) const;

  // The truth of a robot at `position` driving along `travel_yaw` (a pose of a robot's own path):
  // the type there when it is free, clear of walls and arriving at its junction as Sample asks;
  // NONE outside corridors; nullopt otherwise (a robot leaving a junction, crossing a corridor).
  std::optional<core::JunctionType> TruthAt(const Eigen::Vector2d& position, double travel_yaw) const;

 private:
  const OccupancyGrid& grid_;
  const RoomLabelImage& labels_;
  const JunctionTruth& truth_;
  JunctionPoseOptions options_;
  std::vector<float> wall_distance_;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_JUNCTION_POSE_SAMPLER_H_
