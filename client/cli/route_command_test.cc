#include "client/cli/route_command.h"

#include <gtest/gtest.h>

#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

using core::NodeKind;
using core::RouteEndKind;

core::RouteRequest Parsed(const std::string& from, const std::string& to) {
  core::RouteRequest r;
  EXPECT_TRUE(ParseRouteEnd(from, true, r).ok()) << from;
  EXPECT_TRUE(ParseRouteEnd(to, false, r).ok()) << to;
  return r;
}

TEST(ParseRouteEnd, NodesByKindOrBareId) {
  core::RouteRequest r = Parsed("junction:5", "12");
  EXPECT_EQ(r.from_by, RouteEndKind::kNode);
  EXPECT_EQ(r.from_kind, NodeKind::kJunction);
  EXPECT_EQ(r.from_id, 5u);
  EXPECT_EQ(r.to_kind, NodeKind::kPlace);
  EXPECT_EQ(r.to_id, 12u);
}

TEST(ParseRouteEnd, PoseCategoryAndClass) {
  core::RouteRequest r = Parsed("3.5,-2", "category:kitchen");
  EXPECT_EQ(r.from_by, RouteEndKind::kPose);
  EXPECT_DOUBLE_EQ(r.from_x, 3.5);
  EXPECT_DOUBLE_EQ(r.from_y, -2);
  EXPECT_EQ(r.to_by, RouteEndKind::kCategory);
  EXPECT_EQ(r.to_category, "kitchen");
  r = Parsed("1", "class:refrigerator");
  EXPECT_EQ(r.to_by, RouteEndKind::kObjectClass);
  EXPECT_EQ(r.to_class, 72);
  EXPECT_EQ(Parsed("1", "class:72").to_class, 72);
}

TEST(ParseRouteEnd, BadValuesAreNamed) {
  core::RouteRequest r;
  EXPECT_EQ(ParseRouteEnd("room:4", true, r).message(),
            "--from 'room:4': expected place:ID, junction:ID, ID, x,y");
  EXPECT_EQ(ParseRouteEnd("category:kitchen", true, r).message(),
            "--from 'category:kitchen': a route starts at a node or a pose");
  EXPECT_EQ(ParseRouteEnd("class:unicorn", false, r).message(), "--to 'class:unicorn': not a COCO class name or id");
  EXPECT_EQ(ParseRouteEnd("1,x", false, r).message(), "--to '1,x': a pose is x,y in metres");
}

TEST(ParseRouteAvoid, NodesAndEdges) {
  core::RouteRequest r;
  ASSERT_TRUE(ParseRouteAvoid("place:3,junction:5,7,edge:281474976710657", r).ok());
  EXPECT_EQ(r.avoid_nodes, (std::vector<core::RouteNodeRef>{{NodeKind::kPlace, 3}, {NodeKind::kJunction, 5}, {NodeKind::kPlace, 7}}));
  EXPECT_EQ(r.avoid_edges, std::vector<uint64_t>{281474976710657u});
  EXPECT_FALSE(ParseRouteAvoid("edge:x", r).ok());
}

core::RouteReply TwoSteps() {
  core::RouteReply reply;
  reply.length_m = 8.4;
  reply.cost = 8.4;
  reply.steps = {{NodeKind::kJunction, 12, 4, 0, 0, "start at T junction 12", 0},
                 {NodeKind::kPlace, 3, 4, 8.4, 8.4, "8.4 m to the kitchen (place 3)", 9}};
  return reply;
}

TEST(RouteCommand, PrintsTheDirections) {
  EXPECT_EQ(PrintedReply(*CreateRouteCommand(), TwoSteps(), {"--map", "lab", "--from", "junction:12", "--to", "3"}),
            "STEP  NODE         POSITION    EDGE (m)  DIRECTIONS\n"
            "----  -----------  ----------  --------  ------------------------------\n"
            "   1  junction:12  (4.0, 0.0)         -  start at T junction 12\n"
            "   2  place:3      (4.0, 8.4)       8.4  8.4 m to the kitchen (place 3)\n"
            "total 8.4 m\n");
}

TEST(RouteCommand, JsonHoldsEveryField) {
  EXPECT_EQ(PrintedReply(*CreateRouteCommand(), TwoSteps(),
                         {"--map", "lab", "--from", "junction:12", "--to", "3", "--json"}),
            "{\"map_id\":\"lab\",\"length_m\":8.4,\"cost\":8.4,\"cost_unit\":\"m\",\"nodes\":[\"junction:12\","
            "\"place:3\"],\"steps\":[{\"node\":\"junction:12\",\"x\":4,\"y\":0,\"length_m\":0,\"edge_id\":0,"
            "\"instruction\":\"start at T junction 12\"},{\"node\":\"place:3\",\"x\":4,\"y\":8.4,\"length_m\":8.4,"
            "\"edge_id\":9,\"instruction\":\"8.4 m to the kitchen (place 3)\"}]}\n");
}

}  // namespace
}  // namespace placegraph::cli
