#include "service/mapping/st360/block_grid.h"

#include <set>
#include <utility>

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

TEST(BlockGrid, CellsAreFoundWhereTheyWereMadeOnBothSidesOfTheOrigin) {
  BlockGrid<int> grid;
  EXPECT_EQ(grid.Find({0, 0}), nullptr);
  grid.At({-1, -1}) = 7;
  grid.At({3, -4}) = 8;
  ASSERT_NE(grid.Find({-1, -1}), nullptr);
  EXPECT_EQ(*grid.Find({-1, -1}), 7);
  EXPECT_EQ(*grid.Find({3, -4}), 8);
  EXPECT_EQ(grid.Find({-1, 0}), nullptr) << "same block, never made";
  EXPECT_EQ(grid.Find({-5, -1}), nullptr) << "another block";
}

TEST(BlockGrid, ForEachInVisitsExactlyTheMadeCellsInTheRange) {
  BlockGrid<std::pair<int, int>> grid;
  std::set<std::pair<int, int>> made;
  for (int x = -9; x <= 9; ++x) {
    for (int y = -9; y <= 9; ++y) {
      if ((x * 7 + y * 3) % 4 != 0) continue;  // a scattered pattern across block edges
      grid.At({x, y}) = {x, y};
      made.insert({x, y});
    }
  }
  for (auto [lo, hi] : {std::pair{GridCell{-6, -3}, GridCell{2, 5}}, std::pair{GridCell{-1, -1}, GridCell{0, 0}},
                        std::pair{GridCell{4, 4}, GridCell{4, 4}}, std::pair{GridCell{-20, -20}, GridCell{20, 20}}}) {
    std::set<std::pair<int, int>> expected, seen;
    for (const auto& c : made) {
      if (c.first >= lo.x && c.first <= hi.x && c.second >= lo.y && c.second <= hi.y) expected.insert(c);
    }
    grid.ForEachIn(lo, hi, [&](const std::pair<int, int>& cell) { EXPECT_TRUE(seen.insert(cell).second); });
    EXPECT_EQ(seen, expected) << "range (" << lo.x << "," << lo.y << ")..(" << hi.x << "," << hi.y << ")";
  }
}

}  // namespace
}  // namespace placegraph::mapping::st360
