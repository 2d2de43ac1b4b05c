// The place layer goes into the store and comes back as the place queries read it.
#include <chrono>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

StoredPlace MakePlace(uint64_t id, double x) {
  core::Place p;
  p.id = id;
  p.centroid = Eigen::Vector2d(x, 1.0);
  p.extent.extend(Eigen::Vector2d(x - 1, 0));
  p.extent.extend(Eigen::Vector2d(x + 1, 2));
  p.keyframes = {{"r1", id}};
  p.object_counts[56] = 3;  // chairs
  p.object_sightings[56] = 4;  // seen from 4 keyframes
  p.object_counts[62] = 1;  // a tv
  p.object_sightings[62] = 1;
  return StoredPlace::Of(p);
}

TEST_F(SqliteMapStoreTest, PlacesEdgesAndKeyframePlacesComeBack) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {MakePlace(1, 0.0), MakePlace(2, 5.0)};
  update.edges = {core::PlaceEdge{7, 1, 2, core::EdgeKind::kTraversed, 5.0, 2, false}};
  update.keyframe_places = {{{"r1", 1}, 1}, {{"r1", 2}, 2}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());

  auto places = store->ListPlaces("lab");
  ASSERT_TRUE(places.ok()) << places.status().ToString();
  ASSERT_EQ(places->size(), 2u);
  const core::PlaceInfo& first = (*places)[0];
  EXPECT_EQ(first.place_id, 1u);
  EXPECT_EQ(first.keyframes, 1u);
  EXPECT_DOUBLE_EQ(first.max_x, 1.0);
  ASSERT_EQ(first.objects.size(), 2u);
  EXPECT_EQ(first.objects[0], (core::ObjectCount{56, 3, 4}));  // most frequent first, with its sightings
  EXPECT_EQ(first.objects[1], (core::ObjectCount{62, 1, 1}));
  EXPECT_EQ(first.neighbours, std::vector<uint64_t>{2});
  EXPECT_EQ(first.robots, std::vector<std::string>{"r1"});
  auto tail = store->TailKeyframes("lab", "r1", 10);
  ASSERT_TRUE(tail.ok());
  EXPECT_EQ((*tail)[1].place_id, 2u);
  EXPECT_EQ((*store->ListMaps())[0].places, 2u);
}

// A map snapshot reads places and keyframes on two connections while the mapping worker commits:
// a place graph update queued meanwhile lands only after the reads, never between them.
TEST_F(SqliteMapStoreTest, AConsistentReadSeesNoCommitLandBetweenItsReads) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->Flush().ok());
  std::future<Status> committed;
  size_t places_first = 0, places_again = 0;
  uint64_t keyframe_place = 99;
  Status read = store->ReadConsistently([&] {
    places_first = store->ListPlaces("lab")->size();
    committed = std::async(std::launch::async, [&] {
      PlaceGraphUpdate update;
      update.map_id = "lab";
      update.places = {MakePlace(1, 0.0)};
      update.keyframe_places = {{{"r1", 1}, 1}};
      if (Status s = store->EnqueuePlaceGraphUpdate(update); !s.ok()) return s;
      return store->Flush();
    });
    // Long enough for the writer's 20 ms batch delay and its commit, were it not held.
    EXPECT_EQ(committed.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout);
    places_again = store->ListPlaces("lab")->size();
    keyframe_place = (*store->TailKeyframes("lab", "r1", 10))[0].place_id;
    return Status::Ok();
  });
  ASSERT_TRUE(read.ok()) << read.ToString();
  EXPECT_EQ(places_first, 0u);
  EXPECT_EQ(places_again, 0u);
  EXPECT_EQ(keyframe_place, 0u) << "the keyframe names no place the read did not list";
  ASSERT_TRUE(committed.get().ok());
  EXPECT_EQ(store->ListPlaces("lab")->size(), 1u);
  EXPECT_EQ((*store->TailKeyframes("lab", "r1", 10))[0].place_id, 1u);
}

TEST_F(SqliteMapStoreTest, MergedPlaceKeepsItsIdAndNamesItsSurvivor) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {MakePlace(1, 0.0), MakePlace(2, 5.0)};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  update.places = {MakePlace(2, 5.0)};
  update.places[0].merged_into = 1;
  update.places[0].object_counts = {};  // its objects moved to the survivor
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto places = store->ListPlaces("lab");
  ASSERT_TRUE(places.ok());
  ASSERT_EQ(places->size(), 2u);
  EXPECT_EQ((*places)[1].merged_into_id, 1u);
  EXPECT_TRUE((*places)[1].objects.empty());
  EXPECT_EQ((*store->ListMaps())[0].places, 1u);  // live places only
}

TEST_F(SqliteMapStoreTest, ARemovedEdgeIsNoLongerANeighbour) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {MakePlace(1, 0.0), MakePlace(2, 5.0), MakePlace(3, 9.0)};
  update.edges = {core::PlaceEdge{7, 1, 2, core::EdgeKind::kTraversed, 5.0, 1, false},
                  core::PlaceEdge{8, 2, 3, core::EdgeKind::kTraversed, 4.0, 1, false}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  PlaceGraphUpdate removal;
  removal.map_id = "lab";
  removal.removed_edges = {7};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(removal).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto places = store->ListPlaces("lab");
  ASSERT_TRUE(places.ok());
  EXPECT_TRUE((*places)[0].neighbours.empty());
  EXPECT_EQ((*places)[1].neighbours, std::vector<uint64_t>{3});
}

TEST_F(SqliteMapStoreTest, APageOfPlacesIsWholeWithNeighboursOutsideThePage) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {MakePlace(1, 0.0), MakePlace(2, 5.0), MakePlace(3, 9.0)};
  update.edges = {core::PlaceEdge{7, 1, 2, core::EdgeKind::kTraversed, 5.0, 1, false},
                  core::PlaceEdge{8, 2, 3, core::EdgeKind::kTraversed, 4.0, 1, false}};
  update.keyframe_places = {{{"r1", 2}, 2}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto page = store->ListPlaces("lab", 1, 1);
  ASSERT_TRUE(page.ok()) << page.status().ToString();
  ASSERT_EQ(page->size(), 1u);
  const core::PlaceInfo& p = page->front();
  EXPECT_EQ(p.place_id, 2u);
  EXPECT_EQ(p.neighbours, (std::vector<uint64_t>{1, 3}));
  EXPECT_EQ(p.objects.size(), 2u);
  EXPECT_EQ(p.robots, std::vector<std::string>{"r1"});
  EXPECT_EQ(store->ListPlaces("lab", 2, 0)->size(), 1u) << "no limit: place 3 only";
  EXPECT_TRUE(store->ListPlaces("lab", 3, 10)->empty());
}

TEST_F(SqliteMapStoreTest, AReplacingUpdateLeavesNothingOfTheEarlierLayer) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  PlaceGraphUpdate before;
  before.map_id = "lab";
  before.places = {MakePlace(1, 0.0), MakePlace(2, 5.0)};
  before.edges = {core::PlaceEdge{7, 1, 2, core::EdgeKind::kTraversed, 5.0, 1, false}};
  before.keyframe_places = {{{"r1", 1}, 1}, {{"r1", 2}, 2}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(before).ok());
  // A rebuild that made one place of both keyframes.
  PlaceGraphUpdate rebuilt;
  rebuilt.map_id = "lab";
  rebuilt.replaces_layer = true;
  rebuilt.places = {MakePlace(1, 2.5)};
  rebuilt.keyframe_places = {{{"r1", 1}, 1}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(rebuilt).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto places = store->ListPlaces("lab");
  ASSERT_TRUE(places.ok());
  ASSERT_EQ(places->size(), 1u);
  EXPECT_TRUE((*places)[0].neighbours.empty());
  auto tail = store->TailKeyframes("lab", "r1", 10);
  ASSERT_TRUE(tail.ok());
  EXPECT_EQ((*tail)[0].place_id, 1u);
  EXPECT_EQ((*tail)[1].place_id, 0u) << "keyframe 2 has no place in the rebuilt layer";
}

TEST_F(SqliteMapStoreTest, TheMappingLogComesBackInOrderAndOutlivesARebuild) {
  using Kind = MappingLogEntry::Kind;
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  const std::vector<MappingLogEntry> first = {{Kind::kKeyframe, {"r1", 1}, {}},
                                              {Kind::kScan, {"r1", 1}, {}, 7},
                                              {Kind::kDetections, {"r1", 1}, {}},
                                              {Kind::kLoopClosure, {"r2", 4}, {"r1", 1}}};
  const std::vector<MappingLogEntry> second = {{Kind::kKeyframe, {"r2", 5}, {}}, {Kind::kFlush, {}, {}}};
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.log = first;
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  update.replaces_layer = true;
  update.log = second;
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto log = store->LoadMappingLog("lab");
  ASSERT_TRUE(log.ok()) << log.status().ToString();
  std::vector<MappingLogEntry> expected = first;
  expected.insert(expected.end(), second.begin(), second.end());
  EXPECT_EQ(*log, expected);
}

TEST_F(SqliteMapStoreTest, PlacesOfAnUnknownMapAreNotFound) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  EXPECT_EQ(store->ListPlaces("nowhere").status().code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
