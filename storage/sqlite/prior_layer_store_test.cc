// A map's prior junction layer goes into the store and comes back whole; a new import replaces it,
// survives a reopen, and a missing map changes nothing.
#include <gtest/gtest.h>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

PriorLayer TwoForks() {
  PriorLayer layer;
  layer.source = "building.yaml";
  layer.junctions = {{core::JunctionType::kT, 2.0, 3.0}, {core::JunctionType::kEnd, 12.0, 3.0}};
  layer.corridors = {{0, 1, 10.0, 1.6}};
  return layer;
}

TEST_F(SqliteMapStoreTest, PriorLayerComesBackAsImported) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->ReplacePriorLayer("lab", TwoForks()).ok());
  auto stored = store->LoadPriorLayer("lab");
  ASSERT_TRUE(stored.ok()) << stored.status().ToString();
  EXPECT_EQ(stored->source, "building.yaml");
  EXPECT_EQ(stored->junctions, TwoForks().junctions);
  EXPECT_EQ(stored->corridors, TwoForks().corridors);
  auto online = store->ListJunctionLayer("lab");
  ASSERT_TRUE(online.ok());
  EXPECT_TRUE(online->junctions.empty()) << "the prior stays apart from the online layer";
}

TEST_F(SqliteMapStoreTest, NewPriorReplacesTheOldAndSurvivesAReopen) {
  {
    std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
    ASSERT_TRUE(store->ReplacePriorLayer("lab", TwoForks()).ok());
    PriorLayer one;
    one.source = "plan.png";
    one.junctions = {{core::JunctionType::kCross, 5.0, 5.0}};
    ASSERT_TRUE(store->ReplacePriorLayer("lab", one).ok());
  }
  std::unique_ptr<SqliteMapStore> store = Open(OptionsFor(path_));
  auto stored = store->LoadPriorLayer("lab");
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->source, "plan.png");
  ASSERT_EQ(stored->junctions.size(), 1u);
  EXPECT_EQ(stored->junctions[0].type, core::JunctionType::kCross);
  EXPECT_TRUE(stored->corridors.empty());
}

TEST_F(SqliteMapStoreTest, PriorForAMissingMapIsNotFound) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  EXPECT_EQ(store->ReplacePriorLayer("nowhere", TwoForks()).code(), ErrorCode::kNotFound);
  EXPECT_EQ(store->LoadPriorLayer("nowhere").status().code(), ErrorCode::kNotFound);
  auto stored = store->LoadPriorLayer("lab");
  ASSERT_TRUE(stored.ok());
  EXPECT_TRUE(stored->junctions.empty());
}

}  // namespace
}  // namespace placegraph::storage::sqlite
