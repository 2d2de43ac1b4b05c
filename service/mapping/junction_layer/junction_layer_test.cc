// The junction layer on constructed robot runs: a corridor along x with a T at x = 10 and a dead
// end at x = 30 (a robot that reaches x = 29.5 turns round on the spot), classified by a stand-in
// for the laser classifier that answers from the robot's position.
#include "service/mapping/junction_layer/junction_layer.h"

#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

using core::JunctionType;
using Kind = core::JunctionChange::Kind;
using World = std::function<JunctionType(double x)>;

JunctionType Corridor(double x) {
  if (std::abs(x - 10) <= 1.0) return JunctionType::kT;
  if (x >= 28.5) return JunctionType::kEnd;
  return JunctionType::kNone;
}

// One simulated robot: scans every 0.5 m along y = 0 (and every 30° turning), one scan every
// `seconds_per_scan`, ids in order.
class Robot {
 public:
  Robot(std::string id, JunctionLayer& layer, double seconds_per_scan = 0.5)
      : id_(std::move(id)), layer_(layer), scan_period_ns_(static_cast<int64_t>(seconds_per_scan * 1e9)) {}

  // Drives from its position to `to` (turning round on the spot first when it faces away).
  std::vector<core::JunctionChange> DriveTo(double to, const World& world) {
    std::vector<core::JunctionChange> changes;
    const double heading = to >= x_ ? 0.0 : std::numbers::pi;
    if (std::abs(std::remainder(heading - yaw_, 2 * std::numbers::pi)) > 1e-9 && started_) {
      for (int step = 1; step <= 6; ++step) Scan(yaw_ + step * std::numbers::pi / 6, world, changes);
    }
    yaw_ = heading;
    if (!started_) Scan(yaw_, world, changes);
    started_ = true;
    const double step = to >= x_ ? 0.5 : -0.5;
    while (std::abs(to - x_) > 1e-9) {
      x_ += step;
      Scan(yaw_, world, changes);
    }
    return changes;
  }
  int classified() const { return classified_; }
  uint64_t last_scan() const { return scan_id_; }

 private:
  void Scan(double yaw, const World& world, std::vector<core::JunctionChange>& changes) {
    ++scan_id_;
    const ScanPose pose{id_, scan_id_, static_cast<int64_t>(scan_id_) * scan_period_ns_, Eigen::Vector2d(x_, 0), yaw,
                        {id_, scan_id_}};
    const double x = x_;
    for (const core::JunctionChange& c : layer_.Step(pose, [&]() -> std::optional<JunctionType> {
           ++classified_;
           return world(x);
         })) {
      changes.push_back(c);
    }
    yaw_ = yaw;
  }

  std::string id_;
  JunctionLayer& layer_;
  double x_ = 0;
  double yaw_ = 0;
  bool started_ = false;
  const int64_t scan_period_ns_;
  uint64_t scan_id_ = 0;
  int classified_ = 0;
};

size_t Count(const std::vector<core::JunctionChange>& changes, Kind kind) {
  return static_cast<size_t>(std::count_if(changes.begin(), changes.end(), [&](const auto& c) { return c.kind == kind; }));
}

TEST(JunctionLayer, AJunctionAppearsOnceItHasNMinObservationsAtTheirCentroid) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(9.0, Corridor);
  EXPECT_TRUE(layer.junctions().empty()) << "one T observation (x = 9) is a candidate";
  const auto changes = robot.DriveTo(9.5, Corridor);
  EXPECT_EQ(Count(changes, Kind::kJunctionCreated), 1u);
  robot.DriveTo(14, Corridor);
  const auto junctions = layer.junctions();
  ASSERT_EQ(junctions.size(), 1u);
  const core::Junction& t = junctions.begin()->second;
  EXPECT_EQ(t.type, JunctionType::kT);
  EXPECT_NEAR(t.position.x(), 10.0, 1e-9) << "the mean of x = 9, 9.5, ..., 11";
  EXPECT_EQ(t.observations, 5u);
  EXPECT_EQ(t.keyframe.robot_id, "r1");
}

TEST(JunctionLayer, CorridorEdgesJoinJunctionsInTheOrderARobotPassesThem) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(29.5, Corridor);
  robot.DriveTo(0, Corridor);
  const auto junctions = layer.junctions();
  ASSERT_EQ(junctions.size(), 2u);
  EXPECT_EQ(junctions.at(1).type, JunctionType::kT);
  EXPECT_EQ(junctions.at(2).type, JunctionType::kEnd);
  EXPECT_NEAR(junctions.at(2).position.x(), 29.0, 1e-9);
  ASSERT_EQ(layer.edges().size(), 1u);
  const core::CorridorEdge& edge = layer.edges().begin()->second;
  EXPECT_EQ(edge.from, 1u);
  EXPECT_EQ(edge.to, 2u);
  EXPECT_EQ(edge.traversals, 2u) << "there and back";
  // 19 m between the junctions; each pass's closest approach is to the centroid as it then was
  // (the T's first observation at x = 9), and the walk back starts from the dead end's far side.
  EXPECT_NEAR(edge.length_m, 19.5, 1.0);
  EXPECT_NEAR(edge.heading_change_rad, 0.0, 1e-9) << "a straight corridor, whichever way walked";
}

TEST(JunctionLayer, EachTraversalNamesItsRobotEdgeAndStartingJunction) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(29.5, Corridor);
  robot.DriveTo(0, Corridor);
  const std::vector<Traversal> traversals = layer.TakeTraversals();
  ASSERT_EQ(traversals.size(), 2u) << "there and back";
  const uint64_t edge = layer.edges().begin()->first;
  EXPECT_EQ(traversals[0].robot_id, "r1");
  EXPECT_EQ(traversals[0].edge_id, edge);
  EXPECT_EQ(traversals[0].from_junction, 1u) << "from the T";
  EXPECT_EQ(traversals[1].from_junction, 2u) << "back from the dead end";
  EXPECT_TRUE(layer.TakeTraversals().empty()) << "taken once";
  ASSERT_TRUE(layer.JunctionPosition(2).has_value());
  EXPECT_NEAR(layer.JunctionPosition(2)->x(), 29.0, 1e-9);
  EXPECT_FALSE(layer.JunctionPosition(99).has_value());
}

TEST(JunctionLayer, EachTraversalIsTimedBetweenTheScansOfItsClosestApproaches) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer, /*seconds_per_scan=*/1.0);  // 0.5 m/s, and 1 s per 30° turning
  robot.DriveTo(29.5, Corridor);
  robot.DriveTo(26, Corridor);  // leaving the dead end ends its pass: the walk there is traversed
  std::vector<Traversal> traversals = layer.TakeTraversals();
  ASSERT_EQ(traversals.size(), 1u);
  ASSERT_TRUE(traversals[0].seconds);
  const uint64_t edge = layer.edges().begin()->first;
  // Straight at 0.5 m/s between the two closest approaches the length is measured between.
  EXPECT_DOUBLE_EQ(*traversals[0].seconds, 2 * layer.edges().at(edge).length_m);
  const double there = *traversals[0].seconds;
  robot.DriveTo(0, Corridor);
  traversals = layer.TakeTraversals();
  ASSERT_EQ(traversals.size(), 1u);
  ASSERT_TRUE(traversals[0].seconds);
  // Back: the 6 turning scans at the dead end lie between its closest approach and the T's.
  EXPECT_GT(*traversals[0].seconds, there);
  ASSERT_NE(layer.TimesOf(edge), nullptr);
  EXPECT_EQ(layer.TimesOf(edge)->count, 2u);
  EXPECT_DOUBLE_EQ(layer.TimesOf(edge)->MeanS(), (there + *traversals[0].seconds) / 2);
}

TEST(JunctionLayer, TurningOnTheSpotIsNotClassified) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(29.5, Corridor);
  const int before = robot.classified();
  robot.DriveTo(27.0, Corridor);  // six turning scans, then five straight ones
  EXPECT_LT(robot.classified() - before, 11) << "the gate suspends classification while turning";
  EXPECT_EQ(layer.classified_scans(), static_cast<uint64_t>(robot.classified()));
}

TEST(JunctionLayer, PatrolRemovesAJunctionAfterThreePassesWithoutObservingIt) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(29.5, Corridor);
  robot.DriveTo(0, Corridor);
  ASSERT_EQ(layer.junctions().size(), 2u);
  // The T's side corridor is closed off: robots now see a straight corridor there.
  const World closed = [](double x) { return std::abs(x - 10) <= 1.0 ? JunctionType::kNone : Corridor(x); };
  std::vector<core::JunctionChange> changes = robot.DriveTo(29.5, closed);  // pass 1
  auto more = robot.DriveTo(0, closed);                                      // pass 2
  changes.insert(changes.end(), more.begin(), more.end());
  EXPECT_EQ(Count(changes, Kind::kJunctionRemoved), 0u) << "two passes are not yet evidence";
  EXPECT_EQ(layer.junctions().size(), 2u);
  changes = robot.DriveTo(29.5, closed);  // pass 3
  ASSERT_EQ(Count(changes, Kind::kJunctionRemoved), 1u);
  EXPECT_EQ(std::find_if(changes.begin(), changes.end(), [](const auto& c) { return c.kind == Kind::kJunctionRemoved; })->id, 1u);
  EXPECT_EQ(Count(changes, Kind::kEdgeRemoved), 1u) << "its corridor edge goes with it";
  ASSERT_EQ(layer.junctions().size(), 1u);
  EXPECT_EQ(layer.junctions().begin()->second.type, JunctionType::kEnd) << "the dead end is still seen";
}

TEST(JunctionLayer, AJunctionPassedAndObservedAgainKeepsItsPlace) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  // Missed twice (a person stood in the way), then seen: the count starts again.
  robot.DriveTo(29.5, Corridor);
  const World closed = [](double x) { return std::abs(x - 10) <= 1.0 ? JunctionType::kNone : Corridor(x); };
  robot.DriveTo(0, closed);
  robot.DriveTo(29.5, closed);
  robot.DriveTo(0, Corridor);
  robot.DriveTo(29.5, closed);
  robot.DriveTo(0, closed);
  EXPECT_EQ(layer.junctions().size(), 2u);
}

TEST(JunctionLayer, ANewJunctionAppearsWhenADoorOpens) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(29.5, Corridor);
  robot.DriveTo(0, Corridor);
  const World opened = [](double x) { return std::abs(x - 20) <= 0.5 ? JunctionType::kL : Corridor(x); };
  auto changes = robot.DriveTo(29.5, opened);
  EXPECT_EQ(Count(changes, Kind::kJunctionCreated), 1u);
  const auto back = robot.DriveTo(15, opened);  // leaving the dead end ends its pass
  changes.insert(changes.end(), back.begin(), back.end());
  const auto junctions = layer.junctions();
  ASSERT_EQ(junctions.size(), 3u);
  EXPECT_EQ(junctions.at(3).type, JunctionType::kL);
  EXPECT_NEAR(junctions.at(3).position.x(), 20.0, 1e-9);
  // The walk T -> L -> END now goes through it: two new edges.
  EXPECT_EQ(Count(changes, Kind::kEdgeCreated), 2u);
}

TEST(JunctionLayer, ARepeatedOrOlderScanIdChangesNothing) {
  JunctionLayer layer({}, nullptr);
  Robot robot("r1", layer);
  robot.DriveTo(12, Corridor);
  int calls = 0;
  const ScanPose repeat{"r1", robot.last_scan(), 0, Eigen::Vector2d(10, 0), 0, {"r1", 1}};
  EXPECT_TRUE(layer.Step(repeat, [&] { ++calls; return std::optional(JunctionType::kCross); }).empty());
  const ScanPose older{"r1", 1, 0, Eigen::Vector2d(10, 0), 0, {"r1", 1}};
  EXPECT_TRUE(layer.Step(older, [&] { ++calls; return std::optional(JunctionType::kCross); }).empty());
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(layer.junctions().begin()->second.type, JunctionType::kT);
}

TEST(JunctionLayer, ObservationsOfSeveralRobotsMakeOneJunction) {
  JunctionLayerOptions options;
  options.clustering.min_support = 0;  // one scan in a narrow zone: the support rule is JunctionClusters'
  JunctionLayer layer(options, nullptr);
  // Each robot sees the junction once (a narrow zone): neither alone reaches N_min.
  const World narrow = [](double x) { return std::abs(x - 10) <= 0.3 ? JunctionType::kCross : JunctionType::kNone; };
  Robot a("a", layer), b("b", layer);
  a.DriveTo(10.0, narrow);
  a.DriveTo(10.5, [](double) { return JunctionType::kNone; });
  EXPECT_TRUE(layer.junctions().empty());
  b.DriveTo(9.5, narrow);
  b.DriveTo(14, [](double x) { return std::abs(x - 10.2) <= 0.25 ? JunctionType::kCross : JunctionType::kNone; });
  ASSERT_EQ(layer.junctions().size(), 1u);
  EXPECT_EQ(layer.junctions().begin()->second.type, JunctionType::kCross);
  EXPECT_EQ(layer.junctions().begin()->second.observations, 2u);
}

// The junctions (type, position) and edges of two robots' runs, taken one robot after the other
// or interleaved scan by scan, are the same: junctions far apart do not depend on the order.
TEST(JunctionLayer, HowTwoRobotsInterleaveDoesNotChangeTheJunctionsFound) {
  const auto run = [](bool interleaved) {
    JunctionLayer layer({}, nullptr);
    Robot a("a", layer), b("b", layer);
    if (interleaved) {
      for (double x = 0.5; x <= 29.5; x += 0.5) {
        a.DriveTo(x, Corridor);
        b.DriveTo(x, Corridor);
      }
    } else {
      a.DriveTo(29.5, Corridor);
      b.DriveTo(29.5, Corridor);
    }
    std::vector<std::pair<JunctionType, double>> found;
    for (const auto& [id, j] : layer.junctions()) found.emplace_back(j.type, j.position.x());
    return std::make_pair(found, layer.edges().size());
  };
  const auto sequential = run(false);
  const auto interleaved = run(true);
  ASSERT_EQ(sequential.first.size(), 2u);
  ASSERT_EQ(interleaved.first.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(sequential.first[i].first, interleaved.first[i].first);
    EXPECT_NEAR(sequential.first[i].second, interleaved.first[i].second, 1e-9);
  }
  EXPECT_EQ(sequential.second, interleaved.second);
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
