#include "client/cli/place_format.h"

#include <gtest/gtest.h>

namespace placegraph::cli {
namespace {

core::PlaceInfo PlaceWith(std::vector<core::ObjectCount> objects) {
  core::PlaceInfo place;
  place.objects = std::move(objects);
  return place;
}

TEST(TopObjects, ListsTheLargestCountsSeenFromTwoKeyframesOrMore) {
  // As the daemon lists them, by count: a horse one keyframe saw is likely a false detection.
  const core::PlaceInfo office = PlaceWith({{56, 4, 9}, {17, 2, 1}, {62, 1, 3}, {63, 1, 2}});
  EXPECT_EQ(TopObjects(office, 3), "chair x4, tv x1, laptop x1");
  EXPECT_EQ(TopObjects(office, 1), "chair x4");
}

TEST(TopObjects, IsADashWhenEveryClassWasSeenOnce) {
  EXPECT_EQ(TopObjects(PlaceWith({{17, 1, 1}, {56, 1, 1}}), 3), "-");
  EXPECT_EQ(TopObjects(PlaceWith({}), 3), "-");
}

TEST(TopObjects, KeepsClassesWhoseSightingsAreUnknown) {
  // Rows a store wrote before it counted sightings hold 0 until the daemon rewrites them.
  EXPECT_EQ(TopObjects(PlaceWith({{56, 3, 0}, {62, 1, 0}}), 3), "chair x3, tv x1");
}

TEST(WritePlaceJson, CarriesEachClassesSightings) {
  JsonWriter json;
  WritePlaceJson(PlaceWith({{56, 3, 7}}), json);
  EXPECT_NE(json.str().find(R"("name":"chair","count":3,"sightings":7)"), std::string::npos) << json.str();
}

TEST(CategoryText, SaysWhetherClassifierVectorsOrObjectsGaveTheCategory) {
  core::PlaceInfo p;
  EXPECT_EQ(CategoryText(p), "-");
  p.category = "kitchen";
  EXPECT_EQ(CategoryText(p), "kitchen");
  p.category = "office";
  p.category_vectors = 37;
  p.category_probability = 0.934f;
  EXPECT_EQ(CategoryText(p), "office (filtered from 37 classifier vectors, P 0.93)");
}

}  // namespace
}  // namespace placegraph::cli
