#include "client/render/plain_canvas.h"

#include <gtest/gtest.h>

namespace placegraph::render {
namespace {

TEST(MakePlainCanvas, SpansTheKeyframesWithTheMargin) {
  PlainCanvasOptions options;
  options.resolution = 0.5;
  options.margin_m = 1.0;
  auto world = MakePlainCanvas({{"r1", {-2.0, 3.0}, 1}, {"r2", {4.0, 5.0}, 2}}, options);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  const sim::GridGeometry& g = world->grid.geometry();
  EXPECT_EQ(g.width, 16);  // 6 m + 2 x 1 m
  EXPECT_EQ(g.height, 8);  // 2 m + 2 x 1 m
  EXPECT_DOUBLE_EQ(g.origin.x(), -3.0);
  EXPECT_DOUBLE_EQ(g.origin.y(), 2.0);
  EXPECT_EQ(world->grid.CountCells(sim::CellState::kFree), g.num_cells());
  EXPECT_TRUE(world->rooms.empty());
}

TEST(MakePlainCanvas, NoKeyframesGiveASquareAroundTheOrigin) {
  PlainCanvasOptions options;
  options.resolution = 1.0;
  options.margin_m = 0.0;
  auto world = MakePlainCanvas({}, options);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  EXPECT_EQ(world->grid.width(), 10);
  EXPECT_EQ(world->grid.height(), 10);
  EXPECT_DOUBLE_EQ(world->grid.origin().x(), -5.0);
}

TEST(MakePlainCanvas, TooLargeASpanIsRefused) {
  PlainCanvasOptions options;
  options.resolution = 0.05;
  auto world = MakePlainCanvas({{"r1", {0.0, 0.0}, 1}, {"r1", {1e6, 0.0}, 1}}, options);
  ASSERT_FALSE(world.ok());
  EXPECT_EQ(world.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(world.status().message().find("coarser resolution"), std::string::npos);
}

TEST(MakePlainCanvas, ResolutionMustBePositive) {
  PlainCanvasOptions options;
  options.resolution = 0.0;
  EXPECT_EQ(MakePlainCanvas({}, options).status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::render
