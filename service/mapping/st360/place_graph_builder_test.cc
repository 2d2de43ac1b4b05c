#include "service/mapping/st360/place_graph_builder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

using Kind = core::PlaceChange::Kind;

bool Has(const std::vector<core::PlaceChange>& changes, Kind kind, uint64_t id, uint64_t into = 0) {
  return std::any_of(changes.begin(), changes.end(), [&](const core::PlaceChange& c) {
    return c.kind == kind && c.id == id && c.merged_into == into;
  });
}

ClassCounts Objects(uint16_t class_id, uint32_t n) {
  ClassCounts c;
  c.Add(class_id, n);
  return c;
}

TEST(PlaceGraphBuilder, PlaceSemanticsFollowItsKeyframes) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t p = g.CreatePlace(log);
  g.AddKeyframe(p, {"a", 1}, static_cast<uint32_t>(1), {0.0, 0.0}, Objects(56, 2), log);
  g.AddKeyframe(p, {"b", 7}, static_cast<uint32_t>(7), {2.0, 4.0}, Objects(56, 1), log);
  const core::Place& place = g.place(p);
  EXPECT_EQ(place.keyframes.size(), 2u);
  EXPECT_TRUE(place.centroid.isApprox(Eigen::Vector2d(1.0, 2.0)));
  EXPECT_TRUE(place.extent.max().isApprox(Eigen::Vector2d(2.0, 4.0)));
  EXPECT_EQ(place.robots, (std::set<std::string>{"a", "b"}));
  EXPECT_EQ(place.object_counts[56], 2u) << "two chairs seen at once, one seen again: two chairs";
  const auto changes = log.Take();
  EXPECT_TRUE(Has(changes, Kind::kPlaceCreated, p));
  EXPECT_FALSE(Has(changes, Kind::kPlaceUpdated, p)) << "an update of a place created in the same step is implied";
}

TEST(PlaceGraphBuilder, LateObjectsRaiseTheCountsAndAddASighting) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t p = g.CreatePlace(log);
  g.AddKeyframe(p, {"a", 1}, static_cast<uint32_t>(1), {0.0, 0.0}, Objects(62, 3), log);
  log.Take();
  g.AddObjects(p, Objects(62, 1), log);
  EXPECT_EQ(g.place(p).object_counts[62], 3u) << "the most one keyframe saw";
  EXPECT_EQ(g.place(p).object_sightings[62], 2u) << "two keyframes saw it";
  EXPECT_TRUE(Has(log.Take(), Kind::kPlaceUpdated, p));
  g.AddObjects(p, Objects(72, 1), log);
  EXPECT_EQ(g.place(p).object_counts[72], 1u);
  EXPECT_TRUE(Has(log.Take(), Kind::kPlaceUpdated, p));
}

TEST(PlaceGraphBuilder, TraversalsCountOnOneEdge) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t a = g.CreatePlace(log), b = g.CreatePlace(log);
  g.AddKeyframe(a, {"r", 1}, static_cast<uint32_t>(1), {0.0, 0.0}, {}, log);
  g.AddKeyframe(b, {"r", 2}, static_cast<uint32_t>(2), {3.0, 4.0}, {}, log);
  g.Traverse(b, a, log);
  g.Traverse(a, b, log);
  ASSERT_EQ(g.edges().size(), 1u);
  const core::PlaceEdge& e = g.edges().begin()->second;
  EXPECT_EQ(e.from, a);
  EXPECT_EQ(e.to, b);
  EXPECT_EQ(e.traversals, 2u);
  EXPECT_DOUBLE_EQ(e.length_m, 5.0);
  EXPECT_EQ(g.Neighbours(a), (std::vector<uint64_t>{b}));
}

TEST(PlaceGraphBuilder, MergeMovesEverythingAndKeepsIdsStable) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t a = g.CreatePlace(log), b = g.CreatePlace(log);
  g.AddKeyframe(a, {"r", 1}, static_cast<uint32_t>(1), {0.0, 0.0}, Objects(56, 1), log);
  g.AddKeyframe(b, {"s", 2}, static_cast<uint32_t>(2), {2.0, 0.0}, Objects(71, 2), log);
  log.Take();
  g.Merge(b, a, log);
  EXPECT_EQ(g.place(b).merged_into, a);
  EXPECT_EQ(g.Live(b), a);
  EXPECT_FALSE(g.IsLive(b));
  EXPECT_EQ(g.place(b).keyframes.size(), 1u) << "a merged place keeps its list: readers see what moved";
  const core::Place& t = g.place(a);
  EXPECT_EQ(t.keyframes.size(), 2u);
  EXPECT_TRUE(t.centroid.isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_EQ(t.object_counts[56], 1u);
  EXPECT_EQ(t.object_counts[71], 2u);
  EXPECT_EQ(t.robots, (std::set<std::string>{"r", "s"}));
  EXPECT_EQ(g.seqs(a), (std::vector<uint32_t>{1, 2}));
  const auto changes = log.Take();
  EXPECT_TRUE(Has(changes, Kind::kPlaceMerged, b, a));
  EXPECT_TRUE(Has(changes, Kind::kPlaceUpdated, a));
}

TEST(PlaceGraphBuilder, MergeRepointsPlacesMergedBefore) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t a = g.CreatePlace(log), b = g.CreatePlace(log), c = g.CreatePlace(log);
  for (uint64_t p : {a, b, c}) g.AddKeyframe(p, {"r", p}, static_cast<uint32_t>(p), {0.0, 0.0}, {}, log);
  g.Merge(a, b, log);
  log.Take();
  g.Merge(b, c, log);
  EXPECT_EQ(g.place(a).merged_into, c) << "merged_into always names a live place";
  EXPECT_TRUE(Has(log.Take(), Kind::kPlaceMerged, a, c));
}

TEST(PlaceGraphBuilder, MergeMigratesEdges) {
  // a - b - c, and a - c: merging b into a removes a-b (a loop now), folds b-c into a-c.
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t a = g.CreatePlace(log), b = g.CreatePlace(log), c = g.CreatePlace(log), d = g.CreatePlace(log);
  for (uint64_t p : {a, b, c, d}) g.AddKeyframe(p, {"r", p}, static_cast<uint32_t>(p), {static_cast<double>(p), 0.0}, {}, log);
  g.Traverse(a, b, log);
  g.Traverse(b, c, log);
  g.Traverse(b, c, log);
  g.Traverse(a, c, log);
  g.Traverse(b, d, log);
  const uint64_t ab = 1, bc = 2, ac = 3, bd = 4;
  log.Take();
  g.Merge(b, a, log);
  const auto changes = log.Take();
  EXPECT_EQ(g.edges().count(ab), 0u);
  EXPECT_EQ(g.edges().count(bc), 0u);
  ASSERT_EQ(g.edges().count(ac), 1u);
  EXPECT_EQ(g.edges().at(ac).traversals, 3u);
  ASSERT_EQ(g.edges().count(bd), 1u);
  EXPECT_EQ(g.edges().at(bd).from, a) << "re-pointed, same id";
  EXPECT_EQ(g.edges().at(bd).to, d);
  EXPECT_TRUE(Has(changes, Kind::kEdgeRemoved, ab));
  EXPECT_TRUE(Has(changes, Kind::kEdgeRemoved, bc));
  EXPECT_TRUE(Has(changes, Kind::kEdgeUpdated, ac));
  EXPECT_TRUE(Has(changes, Kind::kEdgeUpdated, bd));
  EXPECT_EQ(g.Neighbours(a), (std::vector<uint64_t>{c, d}));
  EXPECT_EQ(g.Neighbours(d), (std::vector<uint64_t>{a}));
}

TEST(PlaceGraphBuilder, SplitMovesKeyframesAndComputesBothPlacesAgain) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t corridor = g.CreatePlace(log), hall = g.CreatePlace(log);
  std::map<uint32_t, Eigen::Vector2d> at = {{1, {0, 0}}, {2, {2, 0}}, {3, {4, 2}}, {4, {4, 4}}};
  std::map<uint32_t, ClassCounts> seen = {{1, Objects(56, 1)}, {2, {}}, {3, Objects(62, 3)}, {4, Objects(62, 1)}};
  for (uint32_t seq = 1; seq <= 4; ++seq) g.AddKeyframe(corridor, {"a", seq}, seq, at[seq], seen[seq], log);
  g.AddKeyframe(hall, {"a", 9}, 9, {0, -2}, {}, log);
  g.Traverse(corridor, hall, log);
  log.Take();

  const uint64_t room = g.Split(
      corridor, {3, 4}, [&](uint32_t seq) { return at.at(seq); },
      [&](uint32_t seq) -> const ClassCounts& { return seen.at(seq); }, log);
  const core::Place& kept = g.place(corridor);
  const core::Place& split = g.place(room);
  EXPECT_TRUE(g.IsLive(room));
  EXPECT_EQ(kept.keyframes, (std::vector<core::KeyframeRef>{{"a", 1}, {"a", 2}}));
  EXPECT_EQ(g.seqs(room), (std::vector<uint32_t>{3, 4}));
  EXPECT_TRUE(kept.centroid.isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(kept.extent.max().isApprox(Eigen::Vector2d(2, 0))) << "the extent shrinks to what stays";
  EXPECT_TRUE(split.centroid.isApprox(Eigen::Vector2d(4, 3)));
  EXPECT_EQ(kept.object_counts[62], 0u) << "the TVs were in the split-off room";
  EXPECT_EQ(kept.object_counts[56], 1u);
  EXPECT_EQ(split.object_counts[62], 3u);
  EXPECT_EQ(split.object_sightings[62], 2u);
  EXPECT_EQ(split.robots, (std::set<std::string>{"a"}));
  ASSERT_EQ(g.edges().size(), 1u);
  EXPECT_NEAR(g.edges().begin()->second.length_m, std::sqrt(5.0), 1e-9) << "the kept place's edge follows its centroid";
  const auto changes = log.Take();
  EXPECT_TRUE(Has(changes, Kind::kPlaceCreated, room));
  EXPECT_TRUE(Has(changes, Kind::kPlaceUpdated, corridor));
  EXPECT_TRUE(Has(changes, Kind::kEdgeUpdated, g.edges().begin()->first));
}

TEST(PlaceGraphBuilder, SplittingALargePlaceCostsOnlyWhatMoves) {
  PlaceGraphBuilder g;
  ChangeLog log;
  const uint64_t network = g.CreatePlace(log);
  const uint32_t n = static_cast<uint32_t>(PlaceGraphBuilder::kExactSplitKeyframes) + 3;  // one more kept
  const ClassCounts none, tv = Objects(62, 2);
  const auto at = [](uint32_t seq) { return Eigen::Vector2d(seq, 0.0); };
  for (uint32_t seq = 0; seq < n; ++seq) g.AddKeyframe(network, {"a", seq}, seq, at(seq), seq >= n - 2 ? tv : none, log);
  const uint64_t room = g.Split(
      network, {n - 2, n - 1}, at, [&](uint32_t seq) -> const ClassCounts& { return seq >= n - 2 ? tv : none; }, log);
  const core::Place& kept = g.place(network);
  EXPECT_EQ(kept.keyframes.size(), n - 2);
  EXPECT_TRUE(kept.centroid.isApprox(Eigen::Vector2d((n - 3) / 2.0, 0.0))) << "sums come apart exactly";
  EXPECT_EQ(kept.object_sightings[62], 0u);
  EXPECT_EQ(kept.object_counts[62], 0u) << "no kept keyframe saw a TV";
  EXPECT_DOUBLE_EQ(kept.extent.max().x(), n - 1.0) << "the extent stays: computing it again would cost the place's size";
  EXPECT_EQ(g.place(room).keyframes.size(), 2u);
  EXPECT_EQ(g.place(room).object_counts[62], 2u);
}

TEST(ChangeLog, ReportsEachChangeOnceInOrder) {
  ChangeLog log;
  log.Add(Kind::kPlaceUpdated, 3);
  log.Add(Kind::kPlaceUpdated, 3);
  log.Add(Kind::kEdgeCreated, 1);
  log.Add(Kind::kEdgeUpdated, 1);
  log.KeyframeAssigned(3, {"r", 1});
  log.KeyframeAssigned(3, {"r", 2});
  const auto changes = log.Take();
  ASSERT_EQ(changes.size(), 4u);
  EXPECT_EQ(changes[0].kind, Kind::kPlaceUpdated);
  EXPECT_EQ(changes[1].kind, Kind::kEdgeCreated);
  EXPECT_EQ(changes[3].keyframe.keyframe_id, 2u);
  EXPECT_TRUE(log.Take().empty());
}

}  // namespace
}  // namespace placegraph::mapping::st360
