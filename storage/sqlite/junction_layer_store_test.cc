// The junction layer goes into the store and comes back as `placegraph junctions` reads it: junctions
// with their place (membership edge), corridor edges with their heading change, removals, a rebuild.
#include <gtest/gtest.h>

#include "service/core/junction_graph.h"
#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

PlaceGraphUpdate JunctionUpdate(JunctionLayerUpdate junctions) {
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.junctions = std::move(junctions);
  return update;
}

constexpr uint64_t kEdge = core::kCorridorEdgeIdBase + 1;

TEST_F(SqliteMapStoreTest, JunctionsAndCorridorEdgesComeBackWithTheirPlaces) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer;
  layer.junctions = {{1, core::JunctionType::kT, 2.0, 3.0, 5, 4}, {2, core::JunctionType::kEnd, 12.0, 3.0, 2, 0}};
  layer.edges = {{kEdge, 1, 2, 10.5, -1.5, 2}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  ASSERT_TRUE(store->Flush().ok());

  auto stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok()) << stored.status().ToString();
  EXPECT_EQ(stored->junctions, layer.junctions) << "types, positions, observations and the place come back";
  EXPECT_EQ(stored->edges, layer.edges);
  const core::MapInfo map = (*store->ListMaps())[0];
  EXPECT_EQ(map.junctions, 2u);
  EXPECT_EQ(map.edges, 2u) << "the corridor edge and junction 1's membership edge";
}

TEST_F(SqliteMapStoreTest, ARemovedJunctionTakesItsMembershipAndARebuildReplacesTheLayer) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer;
  layer.junctions = {{1, core::JunctionType::kT, 2.0, 3.0, 5, 4}, {2, core::JunctionType::kL, 12.0, 3.0, 2, 7}};
  layer.edges = {{kEdge, 1, 2, 10.5, 1.5, 1}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  JunctionLayerUpdate removal;
  removal.removed_junctions = {2};
  removal.removed_edges = {kEdge};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(removal)).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok());
  ASSERT_EQ(stored->junctions.size(), 1u);
  EXPECT_EQ(stored->junctions[0].junction_id, 1u);
  EXPECT_TRUE(stored->edges.empty());
  EXPECT_EQ((*store->ListMaps())[0].edges, 1u) << "junction 2's membership edge went with it";

  JunctionLayerUpdate rebuilt;
  rebuilt.replaces_layer = true;
  rebuilt.junctions = {{3, core::JunctionType::kCross, 0.0, 0.0, 9, 0}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(rebuilt)).ok());
  ASSERT_TRUE(store->Flush().ok());
  stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->junctions, rebuilt.junctions);
  EXPECT_EQ((*store->ListMaps())[0].edges, 0u);
}

// Two junctions and their corridor edge, the layer edge objects stand on.
JunctionLayerUpdate CorridorWithEnds() {
  JunctionLayerUpdate layer;
  layer.junctions = {{1, core::JunctionType::kT, 2.0, 3.0, 5, 0}, {2, core::JunctionType::kEnd, 12.0, 3.0, 2, 0}};
  layer.edges = {{kEdge, 1, 2, 10.0, 0.0, 1}};
  return layer;
}

TEST_F(SqliteMapStoreTest, EdgeObjectsComeBackWithTheLayerAndAreUpsertedByObjectId) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer = CorridorWithEnds();
  layer.edge_objects = {{7, kEdge, 58, 1, 4.5, -1.25, 1, 2, 0}, {3, kEdge, 13, 1, -0.5, 0.75, 0, 1, 1}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  JunctionLayerUpdate refined;
  refined.edge_objects = {{7, kEdge, 58, 1, 4.25, -1.0, 0, 3, 0}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(refined)).ok());
  ASSERT_TRUE(store->Flush().ok());

  auto stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok()) << stored.status().ToString();
  const std::vector<core::EdgeObject> expected = {layer.edge_objects[1], refined.edge_objects[0]};
  EXPECT_EQ(stored->edge_objects, expected) << "by object id, the refined one as last written";
}

TEST_F(SqliteMapStoreTest, AFadedObjectAndTheObjectsOfARemovedEdgeAreGone) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer = CorridorWithEnds();
  layer.edge_objects = {{1, kEdge, 58, 1, 4.5, -1.25, 1, 2, 0}, {2, kEdge, 13, 1, 6.0, 0.75, 0, 1, 0}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  JunctionLayerUpdate faded;
  faded.removed_edge_objects = {2};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(faded)).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok());
  ASSERT_EQ(stored->edge_objects.size(), 1u);
  EXPECT_EQ(stored->edge_objects[0].object_id, 1u);

  JunctionLayerUpdate removal;
  removal.removed_edges = {kEdge};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(removal)).ok());
  ASSERT_TRUE(store->Flush().ok());
  stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok());
  EXPECT_TRUE(stored->edge_objects.empty()) << "a removed edge takes its objects";
}

TEST_F(SqliteMapStoreTest, AnEdgeObjectOnAnEdgeNeverStoredFailsTheStep) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer;
  layer.edge_objects = {{1, kEdge + 5, 58, 1, 4.5, -1.25, 1, 2, 0}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  EXPECT_FALSE(store->Flush().ok()) << "the foreign key refuses an object without its edge";
  auto stored = store->ListJunctionLayer("lab");
  ASSERT_TRUE(stored.ok());
  EXPECT_TRUE(stored->edge_objects.empty());
}

core::TraversalTimes TimesOf(uint64_t edge_id, std::initializer_list<double> seconds) {
  core::TraversalTimes times;
  times.edge_id = edge_id;
  for (double s : seconds) times.Add(s);
  return times;
}

TEST_F(SqliteMapStoreTest, TraversalTimesAreReplacedWholeAndGoWithTheirEdgeOrARebuild) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  JunctionLayerUpdate layer = CorridorWithEnds();
  layer.traversal_times = {TimesOf(kEdge, {12.0})};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  layer.traversal_times = {TimesOf(kEdge, {12.0, 20.0})};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());  // a replayed step
  ASSERT_TRUE(store->SetEdgeTraversalTimes("lab", TimesOf(7, {3.0})).ok());  // a place edge's
  ASSERT_TRUE(store->Flush().ok());
  auto times = store->ListEdgeTraversalTimes("lab");
  ASSERT_TRUE(times.ok()) << times.status().ToString();
  ASSERT_EQ(times->size(), 2u);
  EXPECT_EQ((*times)[1], TimesOf(kEdge, {12.0, 20.0})) << "the last step's, not the sum of all three";

  JunctionLayerUpdate removal;
  removal.removed_edges = {kEdge};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(removal)).ok());
  ASSERT_TRUE(store->Flush().ok());
  times = store->ListEdgeTraversalTimes("lab");
  ASSERT_TRUE(times.ok());
  ASSERT_EQ(times->size(), 1u);
  EXPECT_EQ((*times)[0].edge_id, 7u);

  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(layer)).ok());
  JunctionLayerUpdate rebuilt = CorridorWithEnds();
  rebuilt.replaces_layer = true;
  rebuilt.edges[0].edge_id = kEdge + 1;
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(JunctionUpdate(rebuilt)).ok());
  ASSERT_TRUE(store->Flush().ok());
  times = store->ListEdgeTraversalTimes("lab");
  ASSERT_TRUE(times.ok());
  ASSERT_EQ(times->size(), 1u) << "the rebuild cleared the corridor edges' times, not the place edge's";
  EXPECT_EQ((*times)[0].edge_id, 7u);
}

TEST_F(SqliteMapStoreTest, AnUnknownMapHasNoJunctionLayer) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  EXPECT_EQ(store->ListJunctionLayer("nowhere").status().code(), ErrorCode::kNotFound);
  auto empty = store->ListJunctionLayer("lab");
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->junctions.empty());
}

}  // namespace
}  // namespace placegraph::storage::sqlite
