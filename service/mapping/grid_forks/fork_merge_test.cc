#include "service/mapping/grid_forks/fork_merge.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::grid_forks {
namespace {

TEST(LineIntersection, PerpendicularBisectorsMeetAtTheCrossing) {
  Road east;  // side points across a road heading east at x = 3: the bisector is y = 0
  east.side_a = {3.0, -0.8};
  east.side_b = {3.0, 0.8};
  Road north;  // across a road heading north at y = 2: the bisector is x = 0
  north.side_a = {0.8, 2.0};
  north.side_b = {-0.8, 2.0};
  const auto x = LineIntersection(RoadLineOf(east), RoadLineOf(north), 0.3);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR(x->x(), 0.0, 1e-9);
  EXPECT_NEAR(x->y(), 0.0, 1e-9);
}

TEST(LineIntersection, ParallelLinesDoNotMeet) {
  Road a, b;
  a.side_a = {3.0, -0.8};
  a.side_b = {3.0, 0.8};
  b.side_a = {-3.0, -0.8};
  b.side_b = {-3.0, 0.8};
  EXPECT_FALSE(LineIntersection(RoadLineOf(a), RoadLineOf(b), 0.3).has_value());
}

TEST(MergeForkCandidates, FewCandidatesAreASpeck) {
  ForkCandidate c;
  c.scan.type = core::JunctionType::kEnd;
  c.scan.roads.resize(1);
  GridForkOptions options;
  options.min_candidates = 3;
  EXPECT_TRUE(MergeForkCandidates({c, c}, options).empty());
  EXPECT_EQ(MergeForkCandidates({c, c, c}, options).size(), 1u);
}

}  // namespace
}  // namespace placegraph::mapping::grid_forks
