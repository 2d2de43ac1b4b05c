// placegraph-eval routes as a user runs it: flags, exit codes, the JSON line, end to end on a
// small generated building through a real placegraphd (domain 100).
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "client/eval/eval_commands.h"
#include "client/eval/eval_test_data.h"

namespace placegraph::eval {
namespace {

struct Output {
  int exit_code = -1;
  std::string out, err;
};

Output RunRoutes(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Output o;
  o.exit_code = RunRoutesCommand(args, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

TEST(RoutesCommand, MissingFloorPlanIsAUsageError) {
  const Output o = RunRoutes({"--pairs", "5"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--floorplan"), std::string::npos) << o.err;
}

TEST(RoutesCommand, ANonNumericKappaIsAUsageError) {
  const Output o = RunRoutes({"--generated", "--kappa", "lots"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--kappa"), std::string::npos) << o.err;
}

TEST(RoutesCommand, APlanWithoutCorridorsFails) {
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const Output o = RunRoutes({"--floorplan", plan.floorplan.string(), "--no-fleet-map"});
  EXPECT_EQ(o.exit_code, kExitFailed);
  EXPECT_NE(o.err.find("no corridor edge"), std::string::npos) << o.err;
}

// The figures of one layer add up: every pair is routed or counted apart, a query per edge driven.
void ExpectConsistent(const placegraph::testing::JsonValue& figures, int pairs) {
  const double routed = figures["length"]["routes"].number();
  EXPECT_EQ(figures["pairs"].number(), pairs);
  EXPECT_EQ(routed + figures["no_route"].number() + figures["no_counterpart"].number(), pairs);
  EXPECT_EQ(figures["localizable"]["routes"].number(), routed);
  EXPECT_LE(figures["differing"].number(), routed);
  EXPECT_EQ(figures["per_route_gain"]["routes"].number(), routed);
  EXPECT_LE(std::abs(figures["per_route_gain"]["mean"].number()), 1.0);
  for (const char* cost : {"length", "localizable"}) {
    const placegraph::testing::JsonValue& c = figures[cost];
    EXPECT_GE(c["queries"].number(), c["routes"].number()) << cost;
    EXPECT_LE(c["localized"].number(), c["queries"].number()) << cost;
    EXPECT_GE(c["localized_fraction"].number(), 0.0);
    EXPECT_LE(c["localized_fraction"].number(), 1.0);
  }
}

TEST(RoutesCommand, DrivesBothCostsOnTheTrueGraphAndTheFleetsMap) {
  const Output o = RunRoutes({"--generated", "--seed", "2", "--pairs", "12", "--robots", "2", "--domain", "100", "--json"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = testing::LastJsonLine(o.out);
  ASSERT_TRUE(json.has_value()) << o.out;
  EXPECT_EQ((*json)["kappa"].number(), 1.0);
  EXPECT_EQ((*json)["window_edges"].number(), 4);
  EXPECT_GT((*json)["graph_edges"].number(), 0);
  const placegraph::testing::JsonValue& oracle = (*json)["oracle"];
  ExpectConsistent(oracle, 12);
  ExpectConsistent((*json)["fleet_map"], 12);
  EXPECT_GT((*json)["map_junctions"].number(), 0);
  // Every true junction has itself on the true graph, and the generated building is connected.
  EXPECT_EQ(oracle["length"]["routes"].number(), 12) << o.out;
  // The length route is the shortest, so localizability can only add metres.
  EXPECT_GE(oracle["localizable"]["length_m"].number(), oracle["length"]["length_m"].number() - 1e-6);
  EXPECT_GE(oracle["length_overhead"].number(), -1e-9);
  // On its own graph a robot is found far more often than by chance (1 of the layer's paths of
  // that shape): the drive, the truth and the localizer agree on what a path is.
  EXPECT_GT(oracle["length"]["localized_fraction"].number(), 0.2) << o.out;
  EXPECT_GT(oracle["localizable"]["localized_fraction"].number(), 0.2) << o.out;
}

}  // namespace
}  // namespace placegraph::eval
