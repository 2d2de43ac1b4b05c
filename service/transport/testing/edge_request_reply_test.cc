// Request/reply conformance of the edge service (placegraph edge): every field of its request and
// reply reaches the other side intact across every vendor pair, an unknown-edge error included.
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "service/transport/testing/request_reply_fixture.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::testing {
namespace {

using namespace std::chrono_literals;

core::EdgeListing Listing() {
  core::EdgeListing e;
  e.edge_id = 281474976710657ull;
  e.from_kind = core::NodeKind::kJunction;
  e.from_id = 7;
  e.to_kind = core::NodeKind::kPlace;
  e.to_id = 12;
  e.length_m = 43.8;
  e.traversals = 6;
  e.blocked = true;
  e.reason = std::string(idl::kTextLength, 'r');
  e.changed_by = "robot-7";
  e.changed_ns = -5;
  e.timed_traversals = 4;
  e.mean_s = 12.5;
  e.p50_s = 11.0;
  e.p90_s = 19.75;
  return e;
}

TEST_P(RequestReply, EdgeRequestAndReplyArriveFieldByField) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  core::EdgeRequest asked;
  ASSERT_TRUE(server
                  ->Serve(Service::kEdge,
                          [&](const Request& r) -> Reply {
                            asked = std::get<core::EdgeRequest>(r);
                            core::EdgeReply reply;
                            reply.edges = {Listing()};
                            reply.restrictions = {{9, "tall-bot", "low door"}, {10, "small-bot", ""}};
                            return reply;
                          })
                  .ok());
  const core::EdgeRequest request{"floor-3", core::EdgeCommand::kRestrict, 42, "tall-bot", "low door"};
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(asked.map_id, "floor-3");
  EXPECT_EQ(asked.command, core::EdgeCommand::kRestrict);
  EXPECT_EQ(asked.edge_id, 42u);
  EXPECT_EQ(asked.robot_id, "tall-bot");
  EXPECT_EQ(asked.reason, "low door");
  const auto& edges = std::get<core::EdgeReply>(*reply);
  ASSERT_TRUE(edges.status.ok()) << edges.status.ToString();
  ASSERT_EQ(edges.edges.size(), 1u);
  EXPECT_EQ(edges.edges[0], Listing());
  ASSERT_EQ(edges.restrictions.size(), 2u);
  EXPECT_EQ(edges.restrictions[0], (core::EdgeRestrictionInfo{9, "tall-bot", "low door"}));
  EXPECT_EQ(edges.restrictions[1], (core::EdgeRestrictionInfo{10, "small-bot", ""}));
}

TEST_P(RequestReply, EdgeErrorReachesTheCaller) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kEdge,
                          [&](const Request& r) -> Reply {
                            core::EdgeReply reply;
                            reply.status = NotFound("map 'lab' has no edge " +
                                                    std::to_string(std::get<core::EdgeRequest>(r).edge_id));
                            return reply;
                          })
                  .ok());
  Result<Reply> reply = client->Call(core::EdgeRequest{"lab", core::EdgeCommand::kBlock, 99, "", ""}, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const auto& edges = std::get<core::EdgeReply>(*reply);
  EXPECT_EQ(edges.status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(edges.status.message(), "map 'lab' has no edge 99");
}

}  // namespace
}  // namespace placegraph::transport::testing
