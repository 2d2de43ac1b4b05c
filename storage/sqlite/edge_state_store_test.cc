// Edge states, restrictions and traversal times go into the store, survive a reopen, and a missing
// map or a missing restriction changes nothing.
#include <gtest/gtest.h>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

core::EdgeState Blocked(uint64_t edge, std::string reason) {
  return {edge, true, std::move(reason), "cli", 1'000, 3};
}

TEST_F(SqliteMapStoreTest, EdgeStateSurvivesAReopenAndALaterOpenReplacesIt) {
  {
    std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
    ASSERT_TRUE(store->SetEdgeState("lab", Blocked(7, "pallet")).ok());
    ASSERT_TRUE(store->SetEdgeState("lab", Blocked(2, "wet floor")).ok());
  }
  std::unique_ptr<SqliteMapStore> store = Open(OptionsFor(path_));
  auto states = store->ListEdgeStates("lab");
  ASSERT_TRUE(states.ok()) << states.status().ToString();
  ASSERT_EQ(states->size(), 2u);
  EXPECT_EQ((*states)[0], Blocked(2, "wet floor"));
  EXPECT_EQ((*states)[1], Blocked(7, "pallet"));
  ASSERT_TRUE(store->SetEdgeState("lab", {7, false, "", "robot-1", 2'000, 4}).ok());
  states = store->ListEdgeStates("lab");
  ASSERT_TRUE(states.ok());
  EXPECT_FALSE((*states)[1].blocked);
  EXPECT_EQ((*states)[1].changed_by, "robot-1");
  EXPECT_EQ((*states)[1].traversals_at_change, 4u);
}

// The route handler reads an edge's blocked state with LoadEdge: edge_states wins over the layer's
// column, which a later layer write (traversals up) leaves as the layer has it.
TEST_F(SqliteMapStoreTest, LoadEdgeReadsTheStoredBlockAcrossALayerRewrite) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  auto write_edge = [&](uint32_t traversals) {
    PlaceGraphUpdate update;
    update.map_id = "lab";
    update.edges.push_back(core::PlaceEdge{4, 1, 2, core::EdgeKind::kTraversed, 3.0, traversals, false});
    ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(std::move(update)).ok());
    ASSERT_TRUE(store->Flush().ok());
  };
  write_edge(1);
  EXPECT_FALSE((*store->LoadEdge("lab", 4))->blocked);
  ASSERT_TRUE(store->SetEdgeState("lab", Blocked(4, "pallet")).ok());
  EXPECT_TRUE((*store->LoadEdge("lab", 4))->blocked);
  write_edge(2);
  auto edge = store->LoadEdge("lab", 4);
  ASSERT_TRUE(edge.ok() && edge->has_value());
  EXPECT_TRUE((*edge)->blocked);
  EXPECT_EQ((*edge)->traversals, 2u);
}

TEST_F(SqliteMapStoreTest, EdgeStateOfAMissingMapIsNotFoundAndStoresNothing) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  EXPECT_EQ(store->SetEdgeState("nowhere", Blocked(1, "x")).code(), ErrorCode::kNotFound);
  EXPECT_EQ(store->ListEdgeStates("nowhere").status().code(), ErrorCode::kNotFound);
  EXPECT_TRUE(store->ListEdgeStates("lab")->empty());
}

TEST_F(SqliteMapStoreTest, RestrictionsArePerRobotAndRemovingAMissingOneIsNotFound) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->SetEdgeRestriction("lab", {5, "tall-bot", "low door", 10}).ok());
  ASSERT_TRUE(store->SetEdgeRestriction("lab", {6, "tall-bot", "stairs", 11}).ok());
  ASSERT_TRUE(store->SetEdgeRestriction("lab", {5, "small-bot", "ramp", 12}).ok());
  auto list = store->ListEdgeRestrictions("lab");
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 3u);
  EXPECT_EQ((*list)[0].robot_id, "small-bot");
  ASSERT_TRUE(store->RemoveEdgeRestriction("lab", "tall-bot", 5).ok());
  EXPECT_EQ(store->RemoveEdgeRestriction("lab", "tall-bot", 5).code(), ErrorCode::kNotFound);
  list = store->ListEdgeRestrictions("lab");
  ASSERT_EQ(list->size(), 2u);
  EXPECT_EQ((*list)[1], (core::EdgeRestriction{6, "tall-bot", "stairs", 11}));
}

TEST_F(SqliteMapStoreTest, TraversalTimesAccumulateAcrossAReopen) {
  {
    std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
    ASSERT_TRUE(store->AddEdgeTraversalTime("lab", 9, 10.0).ok());
    ASSERT_TRUE(store->AddEdgeTraversalTime("lab", 9, 14.0).ok());
  }
  std::unique_ptr<SqliteMapStore> store = Open(OptionsFor(path_));
  ASSERT_TRUE(store->AddEdgeTraversalTime("lab", 9, 12.0).ok());
  EXPECT_EQ(store->AddEdgeTraversalTime("nowhere", 9, 1.0).code(), ErrorCode::kNotFound);
  auto times = store->ListEdgeTraversalTimes("lab");
  ASSERT_TRUE(times.ok());
  ASSERT_EQ(times->size(), 1u);
  core::TraversalTimes expected;
  expected.edge_id = 9;
  for (double s : {10.0, 14.0, 12.0}) expected.Add(s);
  EXPECT_EQ((*times)[0], expected);
  EXPECT_DOUBLE_EQ((*times)[0].MeanS(), 12.0);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
