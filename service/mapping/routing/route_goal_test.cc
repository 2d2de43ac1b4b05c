#include "service/mapping/routing/route_goal.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::routing {
namespace {

using core::NodeKind;
using core::RouteEndKind;
using core::RouteError;

// A kitchen (place 1, with a refrigerator) at the origin, an office (place 2) at x = 10, a
// T junction 5 at x = 5 in neither.
RouteGraph Floor() {
  RouteGraph g;
  std::array<uint32_t, core::kObjectClassCount> fridge{};
  fridge[72] = 2;
  g.UpsertPlace(1, {0, 0}, Eigen::AlignedBox2d(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2)), "kitchen", fridge);
  g.UpsertPlace(2, {10, 0}, Eigen::AlignedBox2d(Eigen::Vector2d(8, -2), Eigen::Vector2d(12, 2)), "office", {});
  g.UpsertJunction(5, core::JunctionType::kT, {5, 0}, 0);
  return g;
}

RouteEnd Pose(double x, double y) {
  RouteEnd end;
  end.by = RouteEndKind::kPose;
  end.pose = {x, y};
  return end;
}

NodeRef Ref(const RouteGraph& g, uint32_t index) { return g.nodes()[index].ref; }

TEST(ResolveEnd, NodeById) {
  RouteGraph g = Floor();
  RouteEnd end;
  end.node = {NodeKind::kJunction, 5};
  ResolvedEnd r = ResolveEnd(g, end, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kJunction, 5}));
}

TEST(ResolveEnd, UnknownNodeIsNamed) {
  RouteEnd end;
  end.node = {NodeKind::kPlace, 99};
  ResolvedEnd r = ResolveEnd(Floor(), end, {});
  EXPECT_EQ(r.error, RouteError::kUnknownNode);
  EXPECT_EQ(r.message, "unknown node place:99");
}

TEST(ResolveEnd, PoseInAPlaceSnapsToIt) {
  RouteGraph g = Floor();
  ResolvedEnd r = ResolveEnd(g, Pose(11.5, 1.0), {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kPlace, 2}));
}

TEST(ResolveEnd, PoseNearAJunctionSnapsToTheJunction) {
  RouteGraph g = Floor();
  ResolvedEnd r = ResolveEnd(g, Pose(5.5, 0.5), {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kJunction, 5}));
}

TEST(ResolveEnd, PoseOutsideEverythingSnapsToTheNearestWithinReach) {
  RouteGraph g = Floor();
  ResolvedEnd r = ResolveEnd(g, Pose(0, 6), {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kPlace, 1}));
}

TEST(ResolveEnd, PoseFarFromEverythingIsABadPose) {
  ResolvedEnd r = ResolveEnd(Floor(), Pose(0, 60), {});
  EXPECT_EQ(r.error, RouteError::kBadPose);
  EXPECT_EQ(r.message, "no place or junction within 10.0 m of pose (0.00, 60.00)");
  EXPECT_EQ(ResolveEnd(Floor(), Pose(std::nan(""), 0), {}).error, RouteError::kBadPose);
}

TEST(ResolveEnd, CategoryNamesEveryPlaceOfIt) {
  RouteGraph g = Floor();
  RouteEnd end;
  end.by = RouteEndKind::kCategory;
  end.category = "office";
  ResolvedEnd r = ResolveEnd(g, end, {});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.nodes.size(), 1u);
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kPlace, 2}));
  end.category = "bathroom";
  EXPECT_EQ(ResolveEnd(g, end, {}).error, RouteError::kUnknownCategory);
}

TEST(ResolveEnd, ObjectClassNamesThePlacesThatSawIt) {
  RouteGraph g = Floor();
  RouteEnd end;
  end.by = RouteEndKind::kObjectClass;
  end.object_class = 72;
  ResolvedEnd r = ResolveEnd(g, end, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(Ref(g, r.nodes[0]), (NodeRef{NodeKind::kPlace, 1}));
  end.object_class = 0;  // person: nowhere
  r = ResolveEnd(g, end, {});
  EXPECT_EQ(r.error, RouteError::kUnknownClass);
  EXPECT_EQ(r.message, "no place where a person was seen");
}

}  // namespace
}  // namespace placegraph::mapping::routing
