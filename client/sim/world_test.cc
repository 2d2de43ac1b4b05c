#include "client/sim/world.h"

#include <set>

#include <gtest/gtest.h>

#include "client/sim/fleet_simulator.h"
#include "client/sim/grid_io.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

TEST(MakeGeneratedWorld, BundlesBuildingLabelsAndLandmarks) {
  const auto world = MakeGeneratedWorld(testing::SmallBuildingOptions(), LandmarkOptions{});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  EXPECT_EQ(world->name, "generated-1");
  EXPECT_EQ(world->labels.geometry(), world->grid.geometry());
  EXPECT_EQ(world->rooms.size(), world->labels.max_label());
  EXPECT_GT(world->landmarks.size(), 500u);
  EXPECT_FALSE(world->junctions.empty());
}

TEST(LoadYamlWorld, AWrittenGeneratedMapLoadsBackAsTheSameGrid) {
  const auto generated = MakeGeneratedWorld(testing::SmallBuildingOptions(), LandmarkOptions{});
  ASSERT_TRUE(generated.ok());
  const testing::TempDir dir;
  ASSERT_TRUE(WriteMapYaml(generated->grid, dir.path() / "office.yaml").ok());
  const auto loaded = LoadYamlWorld(dir.path() / "office.yaml", LandmarkOptions{});
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->name, "office");
  EXPECT_EQ(loaded->grid, generated->grid);
  // No label image: the connected free space is one room.
  EXPECT_EQ(loaded->rooms.size(), 1u);
  EXPECT_EQ(loaded->landmarks.size(), generated->landmarks.size());
}

TEST(LoadFloorPlanWorld, RealPlanWithGroundTruthRunsAFleet) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "shared floor plans not found (set PLACEGRAPH_SHARED_DIR)";
  const auto image = *dir / "Freiburg52_scan.png";
  const auto world = LoadFloorPlanWorld(image, LandmarkOptions{}, GroundTruthPathFor(image));
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  EXPECT_EQ(world->name, "Freiburg52_scan");
  EXPECT_EQ(world->rooms.size(), 10u);  // the data README's count
  EXPECT_GT(world->landmarks.size(), 100u);

  FleetOptions options;
  options.tour.num_robots = 2;
  const auto fleet = SimulateFleet(*world, options);
  ASSERT_TRUE(fleet.ok()) << fleet.status().ToString();
  std::set<uint32_t> rooms_seen;
  for (const auto& keyframes : *fleet) {
    EXPECT_GT(keyframes.size(), 20u);
    for (const auto& kf : keyframes) rooms_seen.insert(kf.true_room_label);
  }
  EXPECT_GE(rooms_seen.size(), 5u);
}

TEST(LoadFloorPlanWorld, MissingGroundTruthNamesTheFile) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "shared floor plans not found (set PLACEGRAPH_SHARED_DIR)";
  const auto world = LoadFloorPlanWorld(*dir / "Freiburg52_scan.png", LandmarkOptions{}, *dir / "no_such_gt.png");
  ASSERT_FALSE(world.ok());
  EXPECT_EQ(world.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(world.status().message().find("no_such_gt.png"), std::string::npos);
}

TEST(GroundTruthPathFor, FollowsTheBenchmarkNaming) {
  EXPECT_EQ(GroundTruthPathFor("/d/office_a.png"), std::filesystem::path("/d/office_a_gt_segmentation.png"));
}

}  // namespace
}  // namespace placegraph::sim
