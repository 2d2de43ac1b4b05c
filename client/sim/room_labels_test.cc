#include "client/sim/room_labels.h"

#include <map>

#include <gtest/gtest.h>

#include "client/sim/grid_io.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

GridGeometry Geometry(int w, int h, double res) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  return g;
}

TEST(LabelComponents, DiagonalNeighboursJoinAndSpecksAreNoise) {
  // 10 x 10 cells of 0.2 m: a 5x5 block (1 m²), a diagonal chain touching it, a 2-cell speck.
  const GridGeometry g = Geometry(10, 10, 0.2);
  std::vector<uint8_t> mask(g.num_cells(), 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) mask[g.Index({x, y})] = 1;
  mask[g.Index({5, 5})] = 1;  // touches (4,4) diagonally
  mask[g.Index({8, 8})] = mask[g.Index({9, 8})] = 1;
  const RoomLabelImage labels = LabelComponents(mask, g, 1.0);
  EXPECT_EQ(labels.max_label(), 1u);
  EXPECT_EQ(labels.LabelAt(CellIndex{5, 5}), 1u);
  EXPECT_EQ(labels.LabelAt(CellIndex{8, 8}), 0u);
}

TEST(RoomLabelImage, NearestLabelFindsTheRoomAcrossADoorLine) {
  RoomLabelImage labels(Geometry(5, 1, 0.1));
  labels.set({0, 0}, 4);
  EXPECT_EQ(labels.NearestLabel({2, 0}, 2), 4u);
  EXPECT_EQ(labels.NearestLabel({3, 0}, 2), 0u);
}

TEST(LoadGroundTruthRooms, SizeMismatchIsRejected) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "shared floor plans not found (set PLACEGRAPH_SHARED_DIR)";
  const auto labels = LoadGroundTruthRooms(*dir / "lab_ipa_gt_segmentation.png", Geometry(10, 10, 0.05));
  ASSERT_FALSE(labels.ok());
  EXPECT_NE(labels.status().message().find("lab_ipa_gt_segmentation.png"), std::string::npos);
}

// The room counts the data README documents for every benchmark plan.
TEST(LoadGroundTruthRooms, EveryPlanHasItsDocumentedRoomCount) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "shared floor plans not found (set PLACEGRAPH_SHARED_DIR)";
  const std::map<std::string, uint32_t> expected = {
      {"lab_ipa", 10},    {"lab_c_scan", 17}, {"Freiburg52_scan", 10}, {"Freiburg79_scan", 18},
      {"lab_b_scan", 24}, {"lab_intel", 26},  {"lab_d_scan", 15},      {"NLB", 56},
      {"office_a", 27},   {"office_c", 34},   {"office_d", 25},        {"office_f", 27},
      {"office_h", 21}};
  for (const auto& [name, rooms] : expected) {
    const auto grid = LoadFloorPlan(*dir / (name + ".png"));
    ASSERT_TRUE(grid.ok()) << grid.status().ToString();
    const auto labels = LoadGroundTruthRooms(*dir / (name + "_gt_segmentation.png"), grid->geometry());
    ASSERT_TRUE(labels.ok()) << labels.status().ToString();
    EXPECT_EQ(labels->max_label(), rooms) << name;
  }
}

}  // namespace
}  // namespace placegraph::sim
