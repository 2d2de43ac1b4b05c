#include "service/mapping/st360/place_extent_index.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

PlaceMatchOptions Options() {
  PlaceMatchOptions o;
  o.cell_size_m = 1.0;
  o.references_per_cell = 1;
  return o;
}

TEST(PlaceExtentIndex, FindsPlacesNearAPointNearestFirst) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(2, 20, {1.5, 0.2});
  index.Offer(3, 30, {9.0, 9.0});
  const auto near = index.Near({1.2, 0.2}, 2.0, nullptr);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0].place, 2u);
  EXPECT_EQ(near[0].references, (std::vector<uint32_t>{20}));
  EXPECT_EQ(near[1].place, 1u);
}

TEST(PlaceExtentIndex, KeepsAFewReferencesPerPlaceAndCell) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(1, 11, {0.4, 0.4});  // same cell, same place: not kept
  index.Offer(1, 12, {1.4, 0.4});
  const auto near = index.Near({0.5, 0.5}, 3.0, nullptr);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].references, (std::vector<uint32_t>{10, 12}));
}

TEST(PlaceExtentIndex, ListsOnePlacesReferencesNearAPoint) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(1, 11, {2.5, 0.2});
  index.Offer(1, 12, {6.0, 0.2});  // too far
  index.Offer(2, 20, {0.6, 0.6});  // another place's
  const auto all = index.ReferencesOf(1, {1.0, 0.2}, 2.0, nullptr);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(std::min(all[0].x(), all[1].x()), 0.2);
  EXPECT_EQ(std::max(all[0].x(), all[1].x()), 2.5);
  const auto kept = index.ReferencesOf(1, {1.0, 0.2}, 2.0, [](uint32_t seq) { return seq == 10; });
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].x(), 2.5);
}

TEST(PlaceExtentIndex, SkippedReferencesAreNotCandidates) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(2, 20, {0.6, 0.2});
  const auto near = index.Near({0.5, 0.5}, 2.0, [](uint32_t seq) { return seq == 20; });
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].place, 1u);
}

TEST(PlaceExtentIndex, RelabelMovesReferencesToTheSurvivor) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(2, 20, {3.2, 0.2});
  index.Relabel(2, 1);
  const auto near = index.Near({3.0, 0.0}, 1.0, nullptr);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].place, 1u);
  EXPECT_EQ(near[0].references, (std::vector<uint32_t>{20}));
}

TEST(PlaceExtentIndex, ReassignMovesOnlyTheSplitKeyframesReferences) {
  PlaceExtentIndex index(Options());
  index.Offer(1, 10, {0.2, 0.2});
  index.Offer(1, 11, {3.2, 0.2});
  index.Reassign(1, {{11, Eigen::Vector2d(3.2, 0.2)}}, 2);
  const auto near_split = index.Near({3.0, 0.0}, 1.0, nullptr);
  ASSERT_EQ(near_split.size(), 1u);
  EXPECT_EQ(near_split[0].place, 2u);
  EXPECT_EQ(near_split[0].references, (std::vector<uint32_t>{11}));
  const auto near_kept = index.Near({0.0, 0.0}, 1.0, nullptr);
  ASSERT_EQ(near_kept.size(), 1u);
  EXPECT_EQ(near_kept[0].place, 1u);
  index.Relabel(2, 3);  // the split place's cells are known: a later merge moves its references
  EXPECT_EQ(index.Near({3.0, 0.0}, 1.0, nullptr).at(0).place, 3u);
}

TEST(PlaceExtentIndex, CapsTheCandidatePlaces) {
  PlaceMatchOptions o = Options();
  o.max_candidate_places = 2;
  PlaceExtentIndex index(o);
  for (uint64_t p = 1; p <= 5; ++p) index.Offer(p, static_cast<uint32_t>(p), {0.1 * p, 0.0});
  const auto near = index.Near({0.0, 0.0}, 5.0, nullptr);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0].place, 1u);
  EXPECT_EQ(near[1].place, 2u);
}

TEST(PlaceExtentIndex, AFullCellTakesNoMore) {
  PlaceMatchOptions o = Options();
  o.max_entries_per_cell = 2;
  PlaceExtentIndex index(o);
  for (uint64_t p = 1; p <= 4; ++p) index.Offer(p, static_cast<uint32_t>(p), {0.5, 0.5});
  EXPECT_EQ(index.Near({0.5, 0.5}, 0.5, nullptr).size(), 2u);
}

}  // namespace
}  // namespace placegraph::mapping::st360
