#include "client/sim/grid_io.h"

#include <fstream>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

using testing::TempDir;

TEST(WriteMapYaml, RoundTripKeepsEveryCellAndTheGeometry) {
  GridGeometry g;
  g.width = 37;
  g.height = 23;
  g.resolution = 0.1;
  g.origin = Eigen::Vector2d(-3.25, 7.5);
  OccupancyGrid grid(g, CellState::kFree);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int k = (x * 7 + y * 3) % 5;
      grid.set({x, y}, k == 0 ? CellState::kOccupied : k == 1 ? CellState::kUnknown : CellState::kFree);
    }
  }
  TempDir dir;
  const auto yaml = dir.path() / "floor.yaml";
  ASSERT_TRUE(WriteMapYaml(grid, yaml).ok());
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "floor.pgm"));
  const auto loaded = LoadMapYaml(yaml);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->geometry(), grid.geometry());
  EXPECT_EQ(loaded->cells(), grid.cells());
}

TEST(LoadMapYaml, TopImageRowIsTheHighestWorldRow) {
  TempDir dir;
  {
    std::ofstream pgm(dir.path() / "m.pgm", std::ios::binary);
    pgm << "P5\n2 2\n255\n";
    const unsigned char pixels[] = {0, 254, 254, 254};  // occupied at top-left
    pgm.write(reinterpret_cast<const char*>(pixels), 4);
    std::ofstream(dir.path() / "m.yaml") << "image: m.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\n";
  }
  const auto grid = LoadMapYaml(dir.path() / "m.yaml");
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  EXPECT_EQ(grid->at({0, 1}), CellState::kOccupied);
  EXPECT_EQ(grid->at({0, 0}), CellState::kFree);
  EXPECT_EQ(grid->WorldToCell(Eigen::Vector2d(0.5, 1.5)), (CellIndex{0, 1}));
}

TEST(LoadMapYaml, MissingYamlIsNotFoundAndNamesTheFile) {
  const auto grid = LoadMapYaml("/nonexistent/placegraph/map.yaml");
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(grid.status().message().find("/nonexistent/placegraph/map.yaml"), std::string::npos);
}

TEST(LoadMapYaml, MissingImageNamesBothFiles) {
  TempDir dir;
  std::ofstream(dir.path() / "m.yaml") << "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const auto grid = LoadMapYaml(dir.path() / "m.yaml");
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(grid.status().message().find("m.yaml"), std::string::npos);
  EXPECT_NE(grid.status().message().find("gone.pgm"), std::string::npos);
}

TEST(LoadMapYaml, UndecodableImageIsInvalidArgument) {
  TempDir dir;
  std::ofstream(dir.path() / "junk.png") << "not an image";
  std::ofstream(dir.path() / "m.yaml") << "image: junk.png\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const auto grid = LoadMapYaml(dir.path() / "m.yaml");
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.status().code(), ErrorCode::kInvalidArgument);
}

TEST(LoadFloorPlan, RealPlanHasItsDocumentedSize) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "shared floor plans not found (set PLACEGRAPH_SHARED_DIR)";
  // README: Freiburg52_scan is 32.1 x 17.7 m at 0.05 m per pixel.
  const auto grid = LoadFloorPlan(*dir / "Freiburg52_scan.png");
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  EXPECT_NEAR(grid->width() * grid->resolution(), 32.1, 0.05);
  EXPECT_NEAR(grid->height() * grid->resolution(), 17.7, 0.05);
  const double free_fraction = static_cast<double>(grid->CountCells(CellState::kFree)) / grid->cells().size();
  EXPECT_GT(free_fraction, 0.2);
  EXPECT_LT(free_fraction, 0.9);
  EXPECT_EQ(grid->CountCells(CellState::kUnknown), 0u);
}

}  // namespace
}  // namespace placegraph::sim
