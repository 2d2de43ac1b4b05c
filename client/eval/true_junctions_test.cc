#include "client/eval/true_junctions.h"

#include <gtest/gtest.h>

#include "client/eval/eval_run.h"
#include "client/eval/eval_test_data.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::eval {
namespace {

using core::JunctionType;

std::vector<JunctionPoint> GeneratorJunctions(const sim::World& world) {
  std::vector<JunctionPoint> out;
  for (const sim::GeneratedJunction& j : world.junctions) out.push_back({j.type, j.position});
  return out;
}

// The extraction reads generated buildings as their generator drew them: every junction found
// within the scorer's 1.5 m with its type, nothing else.
TEST(TrueJunctions, AgreeWithTheGeneratorOnGeneratedBuildings) {
  for (const uint64_t seed : {1, 2, 3}) {
    const sim::World& world = sim::testing::SmallWorld(seed);
    ASSERT_FALSE(world.junctions.empty());
    const auto extracted = TrueJunctions(world, sim::SemanticsOptions{}, seed, TrueJunctionOptions{});
    ASSERT_TRUE(extracted.ok()) << extracted.status().ToString();
    const auto score = ScoreJunctionMap(*extracted, GeneratorJunctions(world), {});
    ASSERT_TRUE(score.ok());
    EXPECT_EQ(score->recall, 1.0) << "seed " << seed << ": " << score->matched << " of " << score->truth;
    EXPECT_EQ(score->precision, 1.0) << "seed " << seed << ": " << score->built << " extracted";
    EXPECT_EQ(score->type_accuracy, 1.0) << "seed " << seed;
  }
}

TEST(TrueJunctions, APlanWithoutCorridorsHasNone) {
  const testing::TempDir dir;
  const PlanFiles files = testing::WriteTwoRoomPlan(dir.path());
  const auto world = LoadPlanWorld(files, 1);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  const auto junctions = TrueJunctions(*world, sim::SemanticsOptions{}, 1, TrueJunctionOptions{});
  ASSERT_TRUE(junctions.ok());
  EXPECT_TRUE(junctions->empty());
}

TEST(TrueJunctions, BadOptionsAreRefused) {
  TrueJunctionOptions bad;
  bad.sample_spacing_m = 0.0;
  const auto refused = TrueJunctions(sim::testing::SmallWorld(1), sim::SemanticsOptions{}, 1, bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("sample_spacing_m"), std::string::npos);
}

TEST(VisitedJunctions, KeepsOnlyJunctionsARobotCameNear) {
  const std::vector<JunctionPoint> truth = {{JunctionType::kT, {0, 0}}, {JunctionType::kL, {10, 0}}};
  const auto visited = VisitedJunctions(truth, {{0.5, 1.0}, {5.0, 0.0}}, 1.5);
  ASSERT_EQ(visited.size(), 1u);
  EXPECT_EQ(visited[0].type, JunctionType::kT);
}

}  // namespace
}  // namespace placegraph::eval
