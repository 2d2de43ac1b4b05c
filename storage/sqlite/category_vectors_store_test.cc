// What schema 11 keeps on a real file: a keyframe's classifier vector (the first one stands), its
// place in the listing of what the mapping log lacks, a map's category list, and a place's
// category evidence.
#include <gtest/gtest.h>

#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

using Kind = MappingLogEntry::Kind;

core::CategoryVector VectorOf(uint64_t keyframe_id, std::vector<float> probabilities) {
  return {"lab", "r1", keyframe_id, 1000 + static_cast<int64_t>(keyframe_id), std::move(probabilities)};
}

TEST_F(SqliteMapStoreTest, ACategoryVectorLoadsByItsKeyframeAndTheFirstStands) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  for (uint64_t id : {1, 2}) ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  ASSERT_TRUE(store->EnqueueCategoryVector(VectorOf(2, {0.25f, 0.75f})).ok());
  ASSERT_TRUE(store->EnqueueCategoryVector(VectorOf(2, {0.5f, 0.5f})).ok());  // a second one: ignored
  ASSERT_TRUE(store->Flush().ok());
  Result<core::CategoryVector> loaded = store->LoadCategoryVector("lab", {"r1", 2});
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->map_id, "lab");
  EXPECT_EQ(loaded->robot_id, "r1");
  EXPECT_EQ(loaded->keyframe_id, 2u);
  EXPECT_EQ(loaded->stamp_ns, 1002);
  EXPECT_EQ(loaded->probabilities, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_EQ(store->LoadCategoryVector("lab", {"r1", 1}).status().code(), ErrorCode::kNotFound) << "none arrived";
  EXPECT_EQ(store->LoadCategoryVector("lab", {"r1", 3}).status().code(), ErrorCode::kNotFound) << "no keyframe";
}

TEST_F(SqliteMapStoreTest, AnUnloggedCategoryVectorIsListedAfterItsKeyframe) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  for (uint64_t id : {1, 2}) ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  ASSERT_TRUE(store->EnqueueCategoryVector(VectorOf(1, {1.f})).ok());
  ASSERT_TRUE(store->EnqueueCategoryVector(VectorOf(2, {1.f})).ok());
  PlaceGraphUpdate logged;
  logged.map_id = "lab";
  logged.log = {{Kind::kKeyframe, {"r1", 1}, {}}, {Kind::kCategoryVector, {"r1", 1}, {}}};
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(logged).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<UnloggedInputsPage> page = store->ListUnloggedInputs("lab", {}, 10);
  ASSERT_TRUE(page.ok()) << page.status().ToString();
  const std::vector<MappingLogEntry> want = {{Kind::kKeyframe, {"r1", 2}, {}}, {Kind::kCategoryVector, {"r1", 2}, {}}};
  EXPECT_EQ(page->entries, want);
  Result<std::vector<MappingLogEntry>> log = store->LoadMappingLog("lab");
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log->back().kind, Kind::kCategoryVector) << "the log reads its new kind back";
}

TEST_F(SqliteMapStoreTest, AMapKeepsTheCategoryListItWasCreatedWith) {
  std::unique_ptr<SqliteMapStore> store = Open(OptionsFor(path_));
  const core::MapCategories categories{{"office", "lab", "corridor"}, {0.5, 0.25, 0.25}};
  ASSERT_TRUE(store->CreateMap("lab", categories).ok());
  ASSERT_TRUE(store->CreateMap("plain").ok());
  EXPECT_EQ(store->CreateMap("lab", {{"kitchen"}, {}}).code(), ErrorCode::kAlreadyExists);
  Result<core::MapCategories> loaded = store->LoadMapCategories("lab");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(*loaded, categories) << "a second create changes nothing";
  Result<core::MapCategories> plain = store->LoadMapCategories("plain");
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(plain->names.empty()) << "the default list";
  EXPECT_EQ(store->LoadMapCategories("nowhere").status().code(), ErrorCode::kNotFound);
}

TEST_F(SqliteMapStoreTest, APlaceKeepsTheVectorsItsCategoryWasFilteredFrom) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  PlaceGraphUpdate update;
  update.map_id = "lab";
  StoredPlace place;
  place.id = 4;
  place.category = "lab";
  place.category_vectors = 37;
  place.category_probability = 0.875f;
  update.places.push_back(place);
  ASSERT_TRUE(store->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<std::vector<core::PlaceInfo>> listed = store->ListPlaces("lab");
  ASSERT_TRUE(listed.ok() && listed->size() == 1u);
  EXPECT_EQ((*listed)[0].category, "lab");
  EXPECT_EQ((*listed)[0].category_vectors, 37u);
  EXPECT_FLOAT_EQ((*listed)[0].category_probability, 0.875f);
  Result<std::vector<StoredPlace>> stored = store->ListStoredPlaces("lab");
  ASSERT_TRUE(stored.ok() && stored->size() == 1u);
  EXPECT_EQ((*stored)[0].category_vectors, 37u);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
