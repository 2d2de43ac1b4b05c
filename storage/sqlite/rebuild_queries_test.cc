// The reads a restart's rebuild makes, on a real file: inputs by their keys, the mapping log page
// by page, what the log lacks in a robot's order, and the place each keyframe row names.
#include <gtest/gtest.h>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

using Entry = MappingLogEntry;
using Kind = MappingLogEntry::Kind;

core::Scan ScanOf(const std::string& robot, uint64_t scan_id, uint64_t keyframe_id) {
  core::Scan scan;
  scan.map_id = "lab";
  scan.robot_id = robot;
  scan.scan_id = scan_id;
  scan.keyframe_id = keyframe_id;
  scan.ranges_m = {1.f, 2.f};
  scan.qualities = {1.f, 1.f};
  return scan;
}

core::DetectionSet DetectionsOf(const std::string& robot, uint64_t keyframe_id, uint16_t class_id) {
  core::DetectionSet d{"lab", robot, keyframe_id, 42, {}};
  d.detections.resize(2);
  d.detections[1].class_id = class_id;
  return d;
}

core::LoopClosure ClosureOf(const std::string& robot, uint64_t keyframe_id, const std::string& matched_robot,
                            uint64_t matched_keyframe_id, float score) {
  core::LoopClosure c;
  c.map_id = "lab";
  c.robot_id = robot;
  c.keyframe_id = keyframe_id;
  c.matched_robot_id = matched_robot;
  c.matched_keyframe_id = matched_keyframe_id;
  c.relative_pose = core::Pose::Planar(0.5, -1.0, 0.2);
  c.score = score;
  return c;
}

Status Log(SqliteMapStore* store, const std::string& map_id, std::vector<Entry> log) {
  PlaceGraphUpdate update;
  update.map_id = map_id;
  update.log = std::move(log);
  if (Status s = store->EnqueuePlaceGraphUpdate(update); !s.ok()) return s;
  return store->Flush();
}

// Every page of ListUnloggedInputs, `limit` at a time, joined.
std::vector<Entry> AllUnlogged(SqliteMapStore* store, uint32_t limit) {
  std::vector<Entry> all;
  UnloggedCursor at;
  while (true) {
    Result<UnloggedInputsPage> page = store->ListUnloggedInputs("lab", at, limit);
    EXPECT_TRUE(page.ok()) << page.status().ToString();
    if (!page.ok() || page->entries.empty()) return all;
    all.insert(all.end(), page->entries.begin(), page->entries.end());
    at = page->next;
  }
}

TEST_F(SqliteMapStoreTest, AKeyframeLoadsByItsKeyWithItsDescriptorsOnlyWhenAsked) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  const core::Keyframe sent = MakeKeyframe("lab", "r1", 7);
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 7)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(sent).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<core::Keyframe> whole = store->LoadKeyframe("lab", {"r1", 7}, /*with_descriptors=*/true);
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  EXPECT_EQ(whole->map_id, "lab");
  EXPECT_EQ(whole->robot_id, "r1");
  EXPECT_EQ(whole->keyframe_id, 7u);
  EXPECT_EQ(whole->stamp_ns, sent.stamp_ns);
  EXPECT_EQ(whole->pose.translation, sent.pose.translation);
  EXPECT_EQ(whole->tracking, core::TrackingState::kRelocalized);
  EXPECT_EQ(whole->landmark_ids, sent.landmark_ids);
  EXPECT_EQ(whole->descriptors, sent.descriptors);
  // A rebuild for a segmenter that reads landmark ids only leaves the descriptors in the file.
  Result<core::Keyframe> lean = store->LoadKeyframe("lab", {"r1", 7}, /*with_descriptors=*/false);
  ASSERT_TRUE(lean.ok()) << lean.status().ToString();
  EXPECT_TRUE(lean->descriptors.empty());
  EXPECT_EQ(lean->landmark_ids, sent.landmark_ids);
  EXPECT_EQ(lean->pose.translation, sent.pose.translation);
}

TEST_F(SqliteMapStoreTest, AKeyframeTheMapLacksIsNotFound) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 7)).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<core::Keyframe> missing = store->LoadKeyframe("lab", {"r1", 8}, false);
  EXPECT_EQ(missing.status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(missing.status().message(), "map 'lab' holds no keyframe 8 of robot 'r1'");
  EXPECT_EQ(store->LoadKeyframe("lab", {"r2", 7}, false).status().code(), ErrorCode::kNotFound);
  EXPECT_EQ(store->LoadKeyframe("nowhere", {"r1", 7}, false).status().code(), ErrorCode::kNotFound);
  ASSERT_TRUE(store->Close().ok());
  EXPECT_EQ(store->LoadKeyframe("lab", {"r1", 7}, false).status().code(), ErrorCode::kUnavailable);
}

TEST_F(SqliteMapStoreTest, DetectionsLoadByTheirKeyframeOnceTheyArrived) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  for (uint64_t id : {1, 2}) ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  ASSERT_TRUE(store->EnqueueDetections(DetectionsOf("r1", 2, 72)).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<core::DetectionSet> loaded = store->LoadDetections("lab", {"r1", 2});
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->map_id, "lab");
  EXPECT_EQ(loaded->robot_id, "r1");
  EXPECT_EQ(loaded->keyframe_id, 2u);
  ASSERT_EQ(loaded->detections.size(), 2u);
  EXPECT_EQ(loaded->detections[1].class_id, 72);
  EXPECT_EQ(store->LoadDetections("lab", {"r1", 1}).status().code(), ErrorCode::kNotFound) << "none arrived";
  EXPECT_EQ(store->LoadDetections("lab", {"r1", 3}).status().code(), ErrorCode::kNotFound) << "no keyframe";
}

TEST_F(SqliteMapStoreTest, ALoopClosureLoadsByItsTwoKeyframes) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueLoopClosure(ClosureOf("r1", 5, "r2", 3, 0.5f)).ok());
  ASSERT_TRUE(store->EnqueueLoopClosure(ClosureOf("r1", 5, "r2", 4, 0.75f)).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<core::LoopClosure> loaded = store->LoadLoopClosure("lab", {"r1", 5}, {"r2", 4});
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->matched_keyframe_id, 4u);
  EXPECT_FLOAT_EQ(loaded->score, 0.75f);
  EXPECT_DOUBLE_EQ(loaded->relative_pose.translation.y(), -1.0);
  EXPECT_EQ(store->LoadLoopClosure("lab", {"r2", 4}, {"r1", 5}).status().code(), ErrorCode::kNotFound)
      << "the other way round is another closure";
}

TEST_F(SqliteMapStoreTest, TheMappingLogReadsPageByPageAndHoldsOnlyItsMap) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  ASSERT_TRUE(Log(store.get(), "lab", {{Kind::kKeyframe, {"r1", 1}, {}}, {Kind::kScan, {"r1", 1}, {}, 7}}).ok());
  ASSERT_TRUE(Log(store.get(), "annex", {{Kind::kKeyframe, {"r9", 1}, {}}}).ok());
  ASSERT_TRUE(Log(store.get(), "lab", {{Kind::kDetections, {"r1", 1}, {}}, {Kind::kFlush, {}, {}}}).ok());
  std::vector<Entry> read;
  uint64_t after = 0;
  int pages = 0;
  while (true) {
    Result<MappingLogPage> page = store->LoadMappingLog("lab", after, 3);
    ASSERT_TRUE(page.ok()) << page.status().ToString();
    if (page->entries.empty()) break;
    EXPECT_LE(page->entries.size(), 3u);
    EXPECT_GT(page->last_entry, after);
    read.insert(read.end(), page->entries.begin(), page->entries.end());
    after = page->last_entry;
    ++pages;
  }
  EXPECT_EQ(pages, 2);
  EXPECT_EQ(read, (std::vector<Entry>{{Kind::kKeyframe, {"r1", 1}, {}},
                                      {Kind::kScan, {"r1", 1}, {}, 7},
                                      {Kind::kDetections, {"r1", 1}, {}},
                                      {Kind::kFlush, {}, {}}}));
  EXPECT_EQ(*store->LoadMappingLog("lab"), read) << "the whole log is its pages";
  EXPECT_EQ(store->LoadMappingLog("lab", 0, 0).status().code(), ErrorCode::kInvalidArgument);
}

// What the store took while the segmenter did not, around what it did take (logged): r1/1 was
// mapped with its scan 11 but its detections came later; r1/2 and its scans 13 (arriving first)
// and 12 and its detections were never mapped; r2/1 was mapped, its scan 21 not; scan 30 of r2's
// keyframe 9, never stored, was not; scan 40 belongs to no keyframe; the closure r1/2 -> r2/1
// was mapped, r2/1 -> r1/1 not.
void StoreAPartlyMappedFloor(SqliteMapStore* store) {
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r1", 11, 1)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r2", 30, 9)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 1)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r1", 13, 2)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r1", 12, 2)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r2", 21, 1)).ok());
  ASSERT_TRUE(store->EnqueueScan(ScanOf("r2", 40, 0)).ok());
  ASSERT_TRUE(store->EnqueueDetections(DetectionsOf("r1", 2, 1)).ok());
  ASSERT_TRUE(store->EnqueueDetections(DetectionsOf("r1", 1, 1)).ok());
  ASSERT_TRUE(store->EnqueueLoopClosure(ClosureOf("r2", 1, "r1", 1, 0.5f)).ok());
  ASSERT_TRUE(store->EnqueueLoopClosure(ClosureOf("r1", 2, "r2", 1, 0.5f)).ok());
  ASSERT_TRUE(Log(store, "lab",
                  {{Kind::kKeyframe, {"r1", 1}, {}},
                   {Kind::kScan, {"r1", 1}, {}, 11},
                   {Kind::kKeyframe, {"r2", 1}, {}},
                   {Kind::kLoopClosure, {"r1", 2}, {"r2", 1}},
                   {Kind::kFlush, {}, {}}})
                  .ok());
}

TEST_F(SqliteMapStoreTest, UnloggedInputsListInTheOrderARobotSendsThem) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  StoreAPartlyMappedFloor(store.get());
  const std::vector<Entry> expected = {
      {Kind::kDetections, {"r1", 1}, {}},  // keyframes in arrival order: r1/1, r2/1, r1/2
      {Kind::kScan, {"r2", 1}, {}, 21},
      {Kind::kKeyframe, {"r1", 2}, {}},
      {Kind::kScan, {"r1", 2}, {}, 13},  // its scans in arrival order
      {Kind::kScan, {"r1", 2}, {}, 12},
      {Kind::kDetections, {"r1", 2}, {}},
      {Kind::kScan, {"r2", 9}, {}, 30},  // then scans of keyframes never stored
      {Kind::kLoopClosure, {"r2", 1}, {"r1", 1}},  // then closures
  };
  EXPECT_EQ(AllUnlogged(store.get(), 100), expected);
  EXPECT_EQ(AllUnlogged(store.get(), 1), expected) << "one keyframe, scan or closure a page";
  EXPECT_EQ(store->ListUnloggedInputs("lab", {}, 0).status().code(), ErrorCode::kInvalidArgument);
}

TEST_F(SqliteMapStoreTest, NothingIsUnloggedOnceTheLogNamesEveryInput) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  StoreAPartlyMappedFloor(store.get());
  // The same inputs logged for another map leave this one's unlogged.
  ASSERT_TRUE(Log(store.get(), "annex", AllUnlogged(store.get(), 100)).ok());
  EXPECT_EQ(AllUnlogged(store.get(), 100).size(), 8u);
  ASSERT_TRUE(Log(store.get(), "lab", AllUnlogged(store.get(), 100)).ok());
  EXPECT_TRUE(AllUnlogged(store.get(), 100).empty());
  Result<UnloggedInputsPage> none = store->ListUnloggedInputs("nowhere", {}, 10);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->entries.empty());
}

TEST_F(SqliteMapStoreTest, KeyframePlacesListInArrivalOrderPageByPage) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 5)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("annex", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.keyframe_places = {{{"r2", 5}, 4}, {{"r1", 2}, 3}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto first = store->ListKeyframePlaces("lab", 0, 2);
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  ASSERT_EQ(first->size(), 2u);
  EXPECT_EQ((*first)[0].keyframe, (core::KeyframeRef{"r2", 5}));
  EXPECT_EQ((*first)[0].place_id, 4u);
  EXPECT_EQ((*first)[1].keyframe, (core::KeyframeRef{"r1", 1}));
  EXPECT_EQ((*first)[1].place_id, 0u) << "no place yet";
  EXPECT_LT((*first)[0].row, (*first)[1].row);
  auto second = store->ListKeyframePlaces("lab", (*first)[1].row, 2);
  ASSERT_TRUE(second.ok());
  ASSERT_EQ(second->size(), 1u);
  EXPECT_EQ((*second)[0].keyframe, (core::KeyframeRef{"r1", 2}));
  EXPECT_EQ((*second)[0].place_id, 3u);
  EXPECT_TRUE(store->ListKeyframePlaces("lab", (*second)[0].row, 2)->empty());
}

TEST_F(SqliteMapStoreTest, PlaceEdgesListAsStoredByIdForTheirMapOnly) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  core::Place a, b;
  a.id = 1;
  b.id = 2;
  core::PlaceEdge walked{7, 1, 2, core::EdgeKind::kTraversed, 3.5, 4, false};
  core::PlaceEdge weak{3, 2, 1, core::EdgeKind::kWeak, 1.25, 0, true};
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {StoredPlace::Of(a), StoredPlace::Of(b)};
  update.edges = {walked, weak};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  update.map_id = "annex";
  update.edges = {walked};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto edges = store->ListPlaceEdges("lab");
  ASSERT_TRUE(edges.ok()) << edges.status().ToString();
  ASSERT_EQ(edges->size(), 2u);
  const core::PlaceEdge& first = (*edges)[0];
  EXPECT_EQ(first.id, 3u);
  EXPECT_EQ(first.from, 2u);
  EXPECT_EQ(first.to, 1u);
  EXPECT_EQ(first.kind, core::EdgeKind::kWeak);
  EXPECT_DOUBLE_EQ(first.length_m, 1.25);
  EXPECT_TRUE(first.blocked);
  const core::PlaceEdge& second = (*edges)[1];
  EXPECT_EQ(second.id, 7u);
  EXPECT_EQ(second.kind, core::EdgeKind::kTraversed);
  EXPECT_EQ(second.traversals, 4u);
  EXPECT_FALSE(second.blocked);
  EXPECT_TRUE(store->ListPlaceEdges("nowhere")->empty());
}

TEST_F(SqliteMapStoreTest, StoredPlacesListAsWrittenMergedOnesTooForTheirMapOnly) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  StoredPlace kitchen;
  kitchen.id = 4;
  kitchen.category = "kitchen";
  kitchen.centroid = {1.5, -2.0};
  kitchen.extent = Eigen::AlignedBox2d(Eigen::Vector2d(0.5, -3.0), Eigen::Vector2d(2.5, -1.0));
  kitchen.keyframe_count = 12;
  kitchen.object_counts[45] = 3;
  kitchen.object_counts[60] = 1;
  StoredPlace merged;
  merged.id = 2;
  merged.merged_into = 4;
  merged.keyframe_count = 5;
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.places = {kitchen, merged};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  update.map_id = "annex";
  update.places = {merged};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  auto places = store->ListStoredPlaces("lab");
  ASSERT_TRUE(places.ok()) << places.status().ToString();
  ASSERT_EQ(places->size(), 2u);
  EXPECT_EQ((*places)[0].id, 2u);
  EXPECT_EQ((*places)[0].merged_into, 4u);
  EXPECT_EQ((*places)[0].keyframe_count, 5u);
  const StoredPlace& read = (*places)[1];
  EXPECT_EQ(read.id, 4u);
  EXPECT_EQ(read.merged_into, 0u);
  EXPECT_EQ(read.category, "kitchen");
  EXPECT_EQ(read.centroid, kitchen.centroid);
  EXPECT_EQ(read.extent.min(), kitchen.extent.min());
  EXPECT_EQ(read.extent.max(), kitchen.extent.max());
  EXPECT_EQ(read.keyframe_count, 12u);
  EXPECT_EQ(read.object_counts, kitchen.object_counts);
  EXPECT_TRUE(store->ListStoredPlaces("nowhere")->empty());
}

}  // namespace
}  // namespace placegraph::storage::sqlite
