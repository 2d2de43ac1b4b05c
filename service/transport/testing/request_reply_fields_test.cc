// Request/reply conformance, the payloads: every field of each service's request and reply
// reaches the other side intact, across every vendor pair (instantiated in request_reply_test.cc).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/participant_interface.h"
#include "service/transport/testing/request_reply_fixture.h"
#include "service/transport/testing/test_messages.h"
#include "service/transport/testing/test_transport.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::testing {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

TEST_P(RequestReply, EveryRequestFieldReachesTheServer) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  std::atomic<int> served{0};
  core::MapQueryRequest query;
  core::RouteRequest route;
  ASSERT_TRUE(server
                  ->Serve(Service::kMapQuery,
                          [&](const Request& request) -> Reply {
                            query = std::get<core::MapQueryRequest>(request);
                            ++served;
                            return core::MapQueryReply{};
                          })
                  .ok());
  ASSERT_TRUE(server
                  ->Serve(Service::kRoute,
                          [&](const Request& request) -> Reply {
                            route = std::get<core::RouteRequest>(request);
                            ++served;
                            return core::RouteReply{};
                          })
                  .ok());
  ASSERT_TRUE(
      client->Call(core::MapQueryRequest{core::MapQueryKind::kGetPlace, "floor-3", "robot-a", 17, 9,
                                         {"office", "meeting_room"}, {0.25, 0.75}},
                   3s)
          .ok());
  ASSERT_TRUE(client
                  ->Call(core::RouteRequest{"floor-3", "robot-a", core::NodeKind::kJunction, 4,
                                            core::NodeKind::kPlace, 9, 72, false},
                         3s)
                  .ok());
  ASSERT_EQ(served.load(), 2);
  EXPECT_EQ(query.kind, core::MapQueryKind::kGetPlace);
  EXPECT_EQ(query.map_id, "floor-3");
  EXPECT_EQ(query.robot_id, "robot-a");
  EXPECT_EQ(query.entity_id, 17u);
  EXPECT_EQ(query.limit, 9u);
  EXPECT_EQ(query.categories, (std::vector<std::string>{"office", "meeting_room"}));
  EXPECT_EQ(query.category_prior, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(route.map_id, "floor-3");
  EXPECT_EQ(route.robot_id, "robot-a");
  EXPECT_EQ(route.from_kind, core::NodeKind::kJunction);
  EXPECT_EQ(route.from_id, 4u);
  EXPECT_EQ(route.to_kind, core::NodeKind::kPlace);
  EXPECT_EQ(route.to_id, 9u);
  EXPECT_EQ(route.to_class, 72);
  EXPECT_FALSE(route.avoid_blocked);
}

// Route v2: every field added for pose/category ends, avoid lists, cost and RouteError crosses.
TEST_P(RequestReply, RouteV2FieldsArrive) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  core::RouteRequest seen;
  ASSERT_TRUE(server
                  ->Serve(Service::kRoute,
                          [&](const Request& request) -> Reply {
                            seen = std::get<core::RouteRequest>(request);
                            core::RouteReply reply;
                            reply.status = FailedPrecondition("localizable cost needs the localization layer");
                            reply.error = core::RouteError::kCostUnavailable;
                            reply.cost = 41.5;
                            reply.steps.push_back({core::NodeKind::kPlace, 3, 1, 2, 4.5, "8.4 m to the kitchen", 77});
                            return reply;
                          })
                  .ok());
  core::RouteRequest request;
  request.map_id = "floor-3";
  request.from_by = core::RouteEndKind::kPose;
  request.from_x = 1.25;
  request.from_y = -2.5;
  request.to_by = core::RouteEndKind::kCategory;
  request.to_x = 3.5;
  request.to_y = 4.5;
  request.to_category = "kitchen";
  request.avoid_nodes = {{core::NodeKind::kJunction, 5}, {core::NodeKind::kPlace, 6}};
  request.avoid_edges = {281474976710657u};
  request.cost = core::RouteCost::kLocalizable;
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(seen.from_by, core::RouteEndKind::kPose);
  EXPECT_EQ(seen.from_x, 1.25);
  EXPECT_EQ(seen.from_y, -2.5);
  EXPECT_EQ(seen.to_by, core::RouteEndKind::kCategory);
  EXPECT_EQ(seen.to_x, 3.5);
  EXPECT_EQ(seen.to_y, 4.5);
  EXPECT_EQ(seen.to_category, "kitchen");
  EXPECT_EQ(seen.avoid_nodes, request.avoid_nodes);
  EXPECT_EQ(seen.avoid_edges, request.avoid_edges);
  EXPECT_EQ(seen.cost, core::RouteCost::kLocalizable);
  const auto& route = std::get<core::RouteReply>(*reply);
  EXPECT_EQ(route.status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_EQ(route.error, core::RouteError::kCostUnavailable);
  EXPECT_EQ(route.cost, 41.5);
  ASSERT_EQ(route.steps.size(), 1u);
  EXPECT_EQ(route.steps[0].edge_id, 77u);
}

TEST_P(RequestReply, MegabyteMapQueryReplyArrivesIntact) {
  core::MapQueryReply big = MakeMapQueryReply(400);  // ~1 MB on the wire
  big.status = NotFound("map 'floor-9' does not exist");
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, [&](const Request&) -> Reply { return big; }).ok());
  Result<Reply> reply = client->Call(StatusQuery(1), 5s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  ExpectSameMapQueryReply(big, std::get<core::MapQueryReply>(*reply));
}

TEST_P(RequestReply, LocalizeRequestAndReplyCarryTheirSequences) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  core::LocalizeRequest received;
  ASSERT_TRUE(server
                  ->Serve(Service::kLocalize,
                          [&](const Request& request) -> Reply {
                            received = std::get<core::LocalizeRequest>(request);
                            core::LocalizeReply reply;
                            reply.hypotheses.push_back({{4, 5}, 0.72});
                            reply.hypotheses.push_back({{}, 3.0});
                            return reply;
                          })
                  .ok());
  core::LocalizeRequest request;
  request.map_id = "floor-3";
  request.robot_id = "robot-a";
  request.max_hypotheses = 4;
  request.steps.resize(3);
  request.steps[1] = {core::JunctionType::kT, 1.5f, 12.25f, {{56, -0.5f, 3.0f, -1}}};
  request.steps[2].objects.resize(2);
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const auto& hypotheses = std::get<core::LocalizeReply>(*reply).hypotheses;
  ASSERT_EQ(hypotheses.size(), 2u);
  EXPECT_EQ(hypotheses[0].junction_ids, (std::vector<uint64_t>{4, 5}));
  EXPECT_EQ(hypotheses[0].weight, 0.72);
  EXPECT_EQ(hypotheses[1].weight, 3.0);
  EXPECT_EQ(received.map_id, "floor-3");
  EXPECT_EQ(received.robot_id, "robot-a");
  EXPECT_EQ(received.max_hypotheses, 4u);
  ASSERT_EQ(received.steps.size(), 3u);
  EXPECT_EQ(received.steps[1].junction, core::JunctionType::kT);
  EXPECT_EQ(received.steps[1].turn_rad, 1.5f);
  EXPECT_EQ(received.steps[1].travelled_m, 12.25f);
  ASSERT_EQ(received.steps[1].objects.size(), 1u);
  const core::ObservedObject& object = received.steps[1].objects[0];
  EXPECT_EQ(object.class_id, 56);
  EXPECT_EQ(object.d_e_m, -0.5f);
  EXPECT_EQ(object.d_n_m, 3.0f);
  EXPECT_EQ(object.visibility, -1);
  EXPECT_EQ(received.steps[2].objects.size(), 2u);
}

// Localize v2: the first node's detection, the robot's position in each hypothesis, LocalizeError.
TEST_P(RequestReply, LocalizeV2FieldsArrive) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  core::LocalizeRequest seen;
  ASSERT_TRUE(server
                  ->Serve(Service::kLocalize,
                          [&](const Request& request) -> Reply {
                            seen = std::get<core::LocalizeRequest>(request);
                            core::LocalizeReply reply;
                            reply.status = NotFound("unknown map 'floor-9'");
                            reply.error = core::LocalizeError::kNoJunctionLayer;
                            reply.hypotheses.push_back({{7, 4, 5}, 0.72, 281474976710661u, 3.25, -1.5, 12.75});
                            return reply;
                          })
                  .ok());
  core::LocalizeRequest request;
  request.map_id = "floor-3";
  request.first_node_detected = true;
  request.first_junction = core::JunctionType::kCross;
  request.steps.push_back({core::JunctionType::kEnd, -1.25f, 8.5f, {}});
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_TRUE(seen.first_node_detected);
  EXPECT_EQ(seen.first_junction, core::JunctionType::kCross);
  ASSERT_EQ(seen.steps.size(), 1u);
  EXPECT_EQ(seen.steps[0].junction, core::JunctionType::kEnd);
  EXPECT_EQ(seen.steps[0].turn_rad, -1.25f);
  const auto& localized = std::get<core::LocalizeReply>(*reply);
  EXPECT_EQ(localized.status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(localized.status.message(), "unknown map 'floor-9'");
  EXPECT_EQ(localized.error, core::LocalizeError::kNoJunctionLayer);
  ASSERT_EQ(localized.hypotheses.size(), 1u);
  const core::PathHypothesis& h = localized.hypotheses[0];
  EXPECT_EQ(h.junction_ids, (std::vector<uint64_t>{7, 4, 5}));
  EXPECT_EQ(h.weight, 0.72);
  EXPECT_EQ(h.edge_id, 281474976710661u);
  EXPECT_EQ(h.along_m, 3.25);
  EXPECT_EQ(h.x, -1.5);
  EXPECT_EQ(h.y, 12.75);
}

TEST_P(RequestReply, ConfigEntriesReachTheCallerInOrderAtTheirBounds) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  // The longest key, value and comment the IDL allows, and an empty value, each survive.
  const core::ConfigEntry longest{std::string(128, 'k'), std::string(1024, 'v'),
                                  std::string(256, 'c')};
  ASSERT_TRUE(server
                  ->Serve(Service::kConfig,
                          [&](const Request&) -> Reply {
                            core::ConfigReply reply;
                            reply.entries = {{"max-batch-delay-ms", "20", "longest wait"},
                                             {"db", "", ""},
                                             longest};
                            return reply;
                          })
                  .ok());
  Result<Reply> reply = client->Call(core::ConfigRequest{}, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const core::ConfigReply& config = std::get<core::ConfigReply>(*reply);
  ASSERT_TRUE(config.status.ok()) << config.status.ToString();
  ASSERT_EQ(config.entries.size(), 3u);
  EXPECT_EQ(config.entries[0].key, "max-batch-delay-ms");
  EXPECT_EQ(config.entries[0].value, "20");
  EXPECT_EQ(config.entries[0].comment, "longest wait");
  EXPECT_EQ(config.entries[1].key, "db");
  EXPECT_EQ(config.entries[1].value, "");
  EXPECT_EQ(config.entries[2].key, longest.key);
  EXPECT_EQ(config.entries[2].value, longest.value);
  EXPECT_EQ(config.entries[2].comment, longest.comment);
}

TEST_P(RequestReply, JunctionsAndCorridorEdgesReachTheCallerFieldByField) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  std::string asked_map;
  ASSERT_TRUE(server
                  ->Serve(Service::kJunctions,
                          [&](const Request& r) -> Reply {
                            asked_map = std::get<core::JunctionsRequest>(r).map_id;
                            core::JunctionsReply reply;
                            reply.junctions = {{7, core::JunctionType::kT, 12.5, -3.25, 9, 4},
                                               {9, core::JunctionType::kCross, 0.0, 40.0, 2, 0}};
                            reply.edges = {{281474976710657ull, 7, 9, 43.8, -1.5707, 3}};
                            reply.junction_count = 2;
                            reply.edge_count = 5;  // more than it lists
                            return reply;
                          })
                  .ok());
  Result<Reply> reply = client->Call(core::JunctionsRequest{"floor-3"}, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(asked_map, "floor-3");
  const auto& junctions = std::get<core::JunctionsReply>(*reply);
  ASSERT_TRUE(junctions.status.ok()) << junctions.status.ToString();
  ASSERT_EQ(junctions.junctions.size(), 2u);
  EXPECT_EQ(junctions.junctions[0], (core::JunctionInfo{7, core::JunctionType::kT, 12.5, -3.25, 9, 4}));
  EXPECT_EQ(junctions.junctions[1].type, core::JunctionType::kCross);
  ASSERT_EQ(junctions.edges.size(), 1u);
  EXPECT_EQ(junctions.edges[0], (core::CorridorEdgeInfo{281474976710657ull, 7, 9, 43.8, -1.5707, 3}));
  EXPECT_EQ(junctions.junction_count, 2u);
  EXPECT_EQ(junctions.edge_count, 5u);
}

// A full 1 MiB chunk each way: the snapshot service's reply and the import service's request.
TEST_P(RequestReply, SnapshotAndImportChunksArriveByteForByte) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  std::vector<uint8_t> chunk(idl::kMaxSnapshotChunkBytes);
  for (size_t i = 0; i < chunk.size(); ++i) chunk[i] = static_cast<uint8_t>(i * 7 + i / 251);
  core::ImportRequest asked;
  ASSERT_TRUE(server
                  ->Serve(Service::kSnapshot,
                          [&](const Request& r) -> Reply {
                            const auto& request = std::get<core::SnapshotRequest>(r);
                            core::SnapshotReply reply;
                            reply.snapshot_id = request.snapshot_id + 1;
                            reply.total_bytes = (uint64_t{1} << 32) + 5;
                            reply.chunk_count = 4097;
                            reply.chunk_index = request.chunk_index;
                            reply.chunk = chunk;
                            return reply;
                          })
                  .ok());
  ASSERT_TRUE(server
                  ->Serve(Service::kImport,
                          [&](const Request& r) -> Reply {
                            asked = std::get<core::ImportRequest>(r);
                            core::ImportReply reply;
                            reply.chunks_received = 3;
                            reply.imported = true;
                            reply.places = 12;
                            reply.junctions = 8;
                            reply.keyframes = uint64_t{1} << 33;
                            return reply;
                          })
                  .ok());
  Result<Reply> snapshot = client->Call(core::SnapshotRequest{"floor-3", 41, 2}, 10s);
  ASSERT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  const auto& s = std::get<core::SnapshotReply>(*snapshot);
  ASSERT_TRUE(s.status.ok()) << s.status.ToString();
  EXPECT_EQ(s.snapshot_id, 42u);
  EXPECT_EQ(s.total_bytes, (uint64_t{1} << 32) + 5);
  EXPECT_EQ(s.chunk_count, 4097u);
  EXPECT_EQ(s.chunk_index, 2u);
  EXPECT_TRUE(s.chunk == chunk);
  core::ImportRequest request{"floor-3-copy", 0xfeedfacecafebeefull, 2, 3, 3 * idl::kMaxSnapshotChunkBytes, chunk};
  Result<Reply> imported = client->Call(request, 10s);
  ASSERT_TRUE(imported.ok()) << imported.status().ToString();
  const auto& i = std::get<core::ImportReply>(*imported);
  EXPECT_TRUE(i.imported);
  EXPECT_EQ(i.chunks_received, 3u);
  EXPECT_EQ(i.places, 12u);
  EXPECT_EQ(i.junctions, 8u);
  EXPECT_EQ(i.keyframes, uint64_t{1} << 33);
  EXPECT_EQ(asked.map_id, "floor-3-copy");
  EXPECT_EQ(asked.upload_id, 0xfeedfacecafebeefull);
  EXPECT_EQ(asked.chunk_index, 2u);
  EXPECT_EQ(asked.chunk_count, 3u);
  EXPECT_EQ(asked.total_bytes, 3 * idl::kMaxSnapshotChunkBytes);
  EXPECT_TRUE(asked.chunk == chunk);
}

TEST_P(RequestReply, ServerErrorAndRouteStepsReachTheCaller) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kRoute,
                          [](const Request& request) -> Reply {
                            core::RouteReply reply;
                            if (std::get<core::RouteRequest>(request).to_id == 9) {
                              reply.status = NotFound("place 9 is not in map floor-3");
                              return reply;
                            }
                            if (std::get<core::RouteRequest>(request).to_id == 10) {
                              reply.status = Internal(std::string(300, 'e'));
                              return reply;
                            }
                            reply.length_m = 12.5;
                            reply.steps.push_back({core::NodeKind::kJunction, 3, 1, 2, 4.5,
                                                   "turn left at the T junction"});
                            return reply;
                          })
                  .ok());
  core::RouteRequest request;
  request.map_id = "floor-3";
  request.to_id = 9;
  Result<Reply> missing = client->Call(request, 3s);
  ASSERT_TRUE(missing.ok()) << missing.status().ToString();
  const Status& status = std::get<core::RouteReply>(*missing).status;
  EXPECT_EQ(status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(status.message(), "place 9 is not in map floor-3");
  request.to_id = 10;
  Result<Reply> long_error = client->Call(request, 3s);
  ASSERT_TRUE(long_error.ok()) << long_error.status().ToString();
  EXPECT_EQ(std::get<core::RouteReply>(*long_error).status.code(), ErrorCode::kInternal);
  EXPECT_EQ(std::get<core::RouteReply>(*long_error).status.message(), std::string(256, 'e'))
      << "a message over the IDL's 256 characters is cut, not lost with the reply";
  request.to_id = 4;
  Result<Reply> found = client->Call(request, 3s);
  ASSERT_TRUE(found.ok()) << found.status().ToString();
  const auto& route = std::get<core::RouteReply>(*found);
  EXPECT_TRUE(route.status.ok());
  EXPECT_EQ(route.length_m, 12.5);
  ASSERT_EQ(route.steps.size(), 1u);
  EXPECT_EQ(route.steps[0].kind, core::NodeKind::kJunction);
  EXPECT_EQ(route.steps[0].node_id, 3u);
  EXPECT_EQ(route.steps[0].x, 1);
  EXPECT_EQ(route.steps[0].y, 2);
  EXPECT_EQ(route.steps[0].length_m, 4.5);
  EXPECT_EQ(route.steps[0].instruction, "turn left at the T junction");
}

}  // namespace
}  // namespace placegraph::transport::testing
