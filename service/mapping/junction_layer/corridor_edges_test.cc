#include "service/mapping/junction_layer/corridor_edges.h"

#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

using Kind = core::JunctionChange::Kind;
constexpr double kQuarter = std::numbers::pi / 2;

TEST(CorridorEdges, BothDirectionsCountOnOneEdgeKeptLowIdFirst) {
  CorridorEdges edges;
  std::vector<core::JunctionChange> changes;
  edges.Traverse(1, 2, 10.0, kQuarter, std::nullopt, changes);
  edges.Traverse(2, 1, 12.0, -kQuarter, std::nullopt, changes);
  EXPECT_EQ(changes, (std::vector<core::JunctionChange>{{Kind::kEdgeCreated, 1, 0}, {Kind::kEdgeUpdated, 1, 0}}));
  ASSERT_EQ(edges.edges().size(), 1u);
  const core::CorridorEdge& e = edges.edges().at(1);
  EXPECT_EQ(e.from, 1u);
  EXPECT_EQ(e.to, 2u);
  EXPECT_DOUBLE_EQ(e.length_m, 11.0);
  EXPECT_NEAR(e.heading_change_rad, kQuarter, 1e-12) << "the walk back turned the other way";
  EXPECT_EQ(e.traversals, 2u);
}

TEST(CorridorEdges, TheMeanHeadingChangeWrapsAroundPi) {
  CorridorEdges edges;
  std::vector<core::JunctionChange> changes;
  edges.Traverse(1, 2, 10.0, std::numbers::pi - 0.1, std::nullopt, changes);
  edges.Traverse(1, 2, 10.0, -std::numbers::pi + 0.1, std::nullopt, changes);
  EXPECT_NEAR(std::abs(edges.edges().at(1).heading_change_rad), std::numbers::pi, 1e-9);
}

TEST(CorridorEdges, ARemovedJunctionTakesItsEdges) {
  CorridorEdges edges;
  std::vector<core::JunctionChange> changes;
  edges.Traverse(1, 2, 10.0, 0, std::nullopt, changes);
  edges.Traverse(2, 3, 5.0, 0, std::nullopt, changes);
  changes.clear();
  edges.RemoveJunction(3, changes);
  EXPECT_EQ(changes, (std::vector<core::JunctionChange>{{Kind::kEdgeRemoved, 2, 0}}));
  EXPECT_EQ(edges.edges().size(), 1u);
}

TEST(CorridorEdges, AMergedJunctionsEdgesMoveAndTwinsFold) {
  CorridorEdges edges;
  std::vector<core::JunctionChange> changes;
  edges.Traverse(1, 3, 10.0, 0, std::nullopt, changes);  // edge 1
  edges.Traverse(2, 3, 12.0, 0, std::nullopt, changes);  // edge 2: a twin of 1 once 2 merges into 1
  edges.Traverse(1, 2, 1.0, 0, std::nullopt, changes);   // edge 3: between the two merged junctions
  edges.Traverse(2, 4, 7.0, 0, std::nullopt, changes);   // edge 4: moves to 1-4
  changes.clear();
  edges.MergeJunction(2, 1, changes);
  ASSERT_EQ(edges.edges().size(), 2u);
  EXPECT_DOUBLE_EQ(edges.edges().at(1).length_m, 11.0);
  EXPECT_EQ(edges.edges().at(1).traversals, 2u);
  EXPECT_EQ(edges.edges().at(4).from, 1u);
  EXPECT_EQ(edges.edges().at(4).to, 4u);
  EXPECT_NE(std::find(changes.begin(), changes.end(), core::JunctionChange{Kind::kEdgeRemoved, 2, 0}), changes.end());
  EXPECT_NE(std::find(changes.begin(), changes.end(), core::JunctionChange{Kind::kEdgeRemoved, 3, 0}), changes.end());
}

TEST(CorridorEdges, TimedTraversalsCountPerEdgeAndFoldWithTheirTwin) {
  CorridorEdges edges;
  std::vector<core::JunctionChange> changes;
  edges.Traverse(1, 3, 10.0, 0, 20.0, changes);          // edge 1
  edges.Traverse(3, 1, 10.0, 0, 30.0, changes);          // edge 1, the other way
  edges.Traverse(2, 3, 12.0, 0, 16.0, changes);          // edge 2: a twin of 1 once 2 merges into 1
  edges.Traverse(2, 4, 7.0, 0, std::nullopt, changes);   // edge 3: untimed
  ASSERT_NE(edges.TimesOf(1), nullptr);
  EXPECT_EQ(edges.TimesOf(1)->count, 2u);
  EXPECT_DOUBLE_EQ(edges.TimesOf(1)->MeanS(), 25.0);
  EXPECT_EQ(edges.TimesOf(3), nullptr) << "a traversal without a time times nothing";
  edges.MergeJunction(2, 1, changes);
  ASSERT_NE(edges.TimesOf(1), nullptr);
  EXPECT_EQ(edges.TimesOf(1)->count, 3u);
  EXPECT_EQ(edges.TimesOf(1)->min_s, 16.0);
  EXPECT_EQ(edges.TimesOf(1)->edge_id, 1u);
  EXPECT_EQ(edges.TimesOf(2), nullptr) << "folded into edge 1";
  edges.RemoveJunction(3, changes);
  EXPECT_EQ(edges.TimesOf(1), nullptr) << "gone with its edge";
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
