#include "client/sim/junction_pose_sampler.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "client/sim/robot_simulator.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

// A T: a corridor along x (y in [9, 11]) from x = 2 to 18, a stem down from its middle
// (x in [9, 11]) to y = 2. Every free cell is the corridor, label 1.
struct TWorld {
  TWorld() : grid(testing::SolidGrid(20, 20)) {
    testing::CarveFree(grid, {2, 9}, {18, 11});
    testing::CarveFree(grid, {9, 2}, {11, 11});
    labels = RoomLabelImage(grid.geometry());
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.IsFree({x, y})) labels.set({x, y}, 1);
      }
    }
  }
  OccupancyGrid grid;
  RoomLabelImage labels;
};

TEST(JunctionPoseSampler, RobotsDriveIntoTheJunctionAlongItsCorridors) {
  const TWorld w;
  const JunctionTruth truth(w.grid, w.labels, {1}, JunctionTruthOptions{});
  JunctionPoseOptions options;
  options.heading_noise_deg = 0.0;
  const JunctionPoseSampler sampler(w.grid, w.labels, truth, options);
  Rng rng(1);
  int t_poses = 0, drawn = 0;
  std::array<int, 3> by_heading{};  // +x (from the left arm), -x (from the right arm), +y (up the stem)
  for (int i = 0; i < 300; ++i) {
    const auto pose = sampler.Sample({10, 10}, rng);
    if (!pose) continue;
    ++drawn;
    const Eigen::Vector2d centre(10, 10);
    const Eigen::Vector2d heading(std::cos(pose->yaw), std::sin(pose->yaw));
    // Heading along a corridor axis, towards the centre or at most after_centre_m past it.
    EXPECT_LE((pose->position - centre).dot(heading), options.after_centre_m + 0.4);
    if (heading.x() > 0.99) ++by_heading[0];
    if (heading.x() < -0.99) ++by_heading[1];
    if (heading.y() > 0.99) ++by_heading[2];
    EXPECT_TRUE(w.grid.IsFree(w.grid.WorldToCell(pose->position)));
    EXPECT_EQ(pose->truth, truth.At(1, pose->position));
    t_poses += pose->truth == core::JunctionType::kT ? 1 : 0;
  }
  EXPECT_GT(drawn, 200);
  for (const int n : by_heading) EXPECT_GT(n, 40);
  EXPECT_GT(t_poses, drawn / 3);  // the rest stand too far out: NONE
}

TEST(JunctionPoseSampler, NoPoseOutsideCorridors) {
  const TWorld w;
  const JunctionTruth truth(w.grid, w.labels, {1}, JunctionTruthOptions{});
  const JunctionPoseSampler sampler(w.grid, w.labels, truth, JunctionPoseOptions{});
  Rng rng(1);
  EXPECT_FALSE(sampler.Sample({5, 5}, rng).has_value());  // inside the walls
}

TEST(JunctionPoseOptions, ValidateNamesTheBrokenRule) {
  JunctionPoseOptions o;
  o.min_wall_distance_m = 0.0;
  EXPECT_NE(o.Validate().message().find("min_wall_distance_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
