#include "service/core/listed_place_layer.h"

#include <gtest/gtest.h>

namespace placegraph::core {
namespace {

PlaceInfo Listed(uint64_t id, uint64_t merged_into, std::vector<uint64_t> neighbours = {}) {
  PlaceInfo p;
  p.place_id = id;
  p.merged_into_id = merged_into;
  p.neighbours = std::move(neighbours);
  return p;
}

TEST(ListedPlaceLayer, MergesAreFollowedToTheLivePlace) {
  const std::vector<PlaceInfo> places = {Listed(1, 0), Listed(2, 1), Listed(3, 2), Listed(4, 0)};
  const ListedPlaceLayer layer(places);
  EXPECT_EQ(layer.Live(3), 1u) << "two hops";
  EXPECT_EQ(layer.Live(4), 4u);
  EXPECT_EQ(layer.Live(9), 9u) << "unlisted";
  EXPECT_EQ(layer.Live(0), 0u);
  EXPECT_EQ(layer.live_count(), 2u);
}

TEST(ListedPlaceLayer, AMergeCycleEnds) {
  const std::vector<PlaceInfo> places = {Listed(1, 2), Listed(2, 1)};
  const ListedPlaceLayer layer(places);
  const uint64_t live = layer.Live(1);
  EXPECT_TRUE(live == 1 || live == 2);
}

TEST(ListedPlaceLayer, EdgesJoinLivePlacesOnceWithoutLoops) {
  // 1 and 2 are neighbours both ways; 3 was merged into 1, so 2-3 is 1-2 again and 1-3 a loop.
  const std::vector<PlaceInfo> places = {Listed(1, 0, {2, 3}), Listed(2, 0, {1, 3, 4}), Listed(3, 1), Listed(4, 0, {2})};
  const ListedPlaceLayer layer(places);
  EXPECT_EQ(layer.LiveEdges(), (std::vector<std::pair<uint64_t, uint64_t>>{{1, 2}, {2, 4}}));
}

}  // namespace
}  // namespace placegraph::core
