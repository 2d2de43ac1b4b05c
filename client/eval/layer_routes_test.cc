// LayerRoutePlanner: by length the shortest route; by localizability a slightly longer one whose
// corridors W tells apart, over one whose corridors have twins elsewhere on the floor.
#include "client/eval/layer_routes.h"

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

using core::JunctionType;

core::JunctionInfo Junction(uint64_t id, JunctionType type, double x, double y) {
  core::JunctionInfo j;
  j.junction_id = id;
  j.type = type;
  j.x = x;
  j.y = y;
  j.observations = 1;
  return j;
}

core::CorridorEdgeInfo Edge(uint64_t id, uint64_t from, uint64_t to, double length) {
  core::CorridorEdgeInfo e;
  e.edge_id = id;
  e.from_id = from;
  e.to_id = to;
  e.length_m = length;
  e.traversals = 1;
  return e;
}

// 1 -> 4 via 2 (2 x 10 m, no objects, and two corridors alike elsewhere: 5-6, 6-7) or via 3
// (2 x 10.5 m, CROSS in the middle, objects along both).
LocalizationLayer Floor() {
  LocalizationLayer layer;
  layer.junctions = {Junction(1, JunctionType::kT, 0, 0),    Junction(2, JunctionType::kL, 7, 7),
                     Junction(3, JunctionType::kCross, 7, -7), Junction(4, JunctionType::kT, 14, 0),
                     Junction(5, JunctionType::kT, 40, 0),   Junction(6, JunctionType::kL, 47, 7),
                     Junction(7, JunctionType::kT, 54, 0)};
  layer.edges = {Edge(1, 1, 2, 10), Edge(2, 2, 4, 10), Edge(3, 1, 3, 10.5), Edge(4, 3, 4, 10.5),
                 Edge(5, 5, 6, 10), Edge(6, 6, 7, 10)};
  uint64_t id = 0;
  // Different classes on the two, placed off-centre so neither reads like the other or its reverse.
  const std::pair<uint16_t, double> on_3[] = {{56, 1.0}, {58, 3.0}, {72, 9.0}};
  const std::pair<uint16_t, double> on_4[] = {{0, 1.5}, {13, 2.5}, {62, 8.0}};
  for (const auto& [cls, d_n] : on_3) layer.objects.push_back({++id, 3, cls, 1, d_n, 1.0, 0, 3, 0});
  for (const auto& [cls, d_n] : on_4) layer.objects.push_back({++id, 4, cls, 3, d_n, 1.0, 0, 3, 0});
  return layer;
}

TEST(LayerRoutePlanner, ByLengthTakesTheShortestRoute) {
  LayerRoutePlanner planner(Floor(), 1.0);
  const auto route = planner.Find(1, 4, core::RouteCost::kLength);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(route->junction_ids, (std::vector<uint64_t>{1, 2, 4}));
  EXPECT_EQ(route->edge_ids, (std::vector<uint64_t>{1, 2}));
  EXPECT_DOUBLE_EQ(route->length_m, 20.0);
}

TEST(LayerRoutePlanner, ByLocalizabilityTakesTheCorridorsWTellsApart) {
  LayerRoutePlanner planner(Floor(), 1.0);
  EXPECT_LT(planner.separations().at(1), planner.separations().at(3));
  const auto route = planner.Find(1, 4, core::RouteCost::kLocalizable);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(route->junction_ids, (std::vector<uint64_t>{1, 3, 4}));
  EXPECT_DOUBLE_EQ(route->length_m, 21.0);
}

TEST(LayerRoutePlanner, WithKappaZeroLocalizabilityCostsLength) {
  LayerRoutePlanner planner(Floor(), 0.0);
  const auto route = planner.Find(1, 4, core::RouteCost::kLocalizable);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(route->junction_ids, (std::vector<uint64_t>{1, 2, 4}));
}

TEST(LayerRoutePlanner, UnknownOrUnreachableEndsHaveNoRoute) {
  LayerRoutePlanner planner(Floor(), 1.0);
  EXPECT_FALSE(planner.Find(1, 99, core::RouteCost::kLength).has_value());
  EXPECT_FALSE(planner.Find(1, 5, core::RouteCost::kLocalizable).has_value());
}

}  // namespace
}  // namespace placegraph::eval
