// Request/reply through real Fast DDS transports in one process (loopback UDP). Each test has its
// own domain id.
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/fastdds/fastdds_transport.h"
#include "service/transport/fastdds/test_messages.h"
#include "service/transport/fastdds/test_transport.h"

namespace placegraph::transport::fastdds {
namespace {

using ::testing::HasSubstr;
using testing::MakeTransport;
using namespace std::chrono_literals;

core::MapQueryRequest StatusQuery(uint64_t tag) {
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kStatus;
  request.map_id = "floor-3";
  request.entity_id = tag;
  return request;
}

// Answers map_query with keyframes_total set to the request's entity_id, so each caller can tell
// its own reply from another's.
Reply EchoEntityId(const Request& request) {
  core::MapQueryReply reply;
  reply.keyframes_total = std::get<core::MapQueryRequest>(request).entity_id;
  return reply;
}

TEST(FastDdsRequestReply, ConcurrentCallersEachGetTheirOwnReply) {
  auto server = MakeTransport(115, "server");
  auto first = MakeTransport(115, "client-1");
  auto second = MakeTransport(115, "client-2");
  ASSERT_TRUE(server && first && second);
  EXPECT_NE(first->client_id(), second->client_id());
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());

  // Two transports, two threads each, all calling at once.
  std::vector<std::thread> callers;
  std::vector<int> answered(4, 0);
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&, c] {
      FastDdsTransport& client = c % 2 == 0 ? *first : *second;
      for (uint64_t i = 0; i < 20; ++i) {
        const uint64_t tag = c * 1000 + i;
        Result<Reply> reply = client.Call(StatusQuery(tag), 3s);
        if (!reply.ok()) continue;
        if (std::get<core::MapQueryReply>(*reply).keyframes_total == tag) ++answered[c];
      }
    });
  }
  for (std::thread& caller : callers) caller.join();
  for (int c = 0; c < 4; ++c) EXPECT_EQ(answered[c], 20) << "caller " << c;
}

TEST(FastDdsRequestReply, CallWithoutServerTimesOutAfterRoughlyTheTimeout) {
  auto client = MakeTransport(116, "client");
  ASSERT_TRUE(client);
  const auto start = std::chrono::steady_clock::now();
  Result<Reply> reply = client->Call(StatusQuery(1), 300ms);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  ASSERT_FALSE(reply.ok());
  EXPECT_EQ(reply.status().code(), ErrorCode::kTimeout);
  EXPECT_EQ(reply.status().message(), "no placegraph service answered map_query within 300 ms");
  EXPECT_GE(elapsed, 300ms);
  EXPECT_LT(elapsed, 1000ms);
}

TEST(FastDdsRequestReply, MegabyteMapQueryReplyArrivesIntact) {
  const core::MapQueryReply big = testing::MakeMapQueryReply(400);  // ~1 MB on the wire
  auto server = MakeTransport(117, "server");
  auto client = MakeTransport(117, "client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, [&](const Request&) -> Reply { return big; }).ok());
  Result<Reply> reply = client->Call(StatusQuery(1), 5s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  testing::ExpectSameMapQueryReply(big, std::get<core::MapQueryReply>(*reply));
}

TEST(FastDdsRequestReply, ServerErrorReachesTheCaller) {
  auto server = MakeTransport(118, "server");
  auto client = MakeTransport(118, "client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kRoute,
                          [](const Request&) -> Reply {
                            core::RouteReply reply;
                            reply.status = NotFound("place 9 is not in map floor-3");
                            return reply;
                          })
                  .ok());
  core::RouteRequest request;
  request.map_id = "floor-3";
  request.to_id = 9;
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const Status& status = std::get<core::RouteReply>(*reply).status;
  EXPECT_EQ(status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(status.message(), "place 9 is not in map floor-3");
}

TEST(FastDdsRequestReply, ReplyBeyondTheIdlBoundsBecomesAnInternalError) {
  auto server = MakeTransport(119, "server");
  auto client = MakeTransport(119, "client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kLocalize,
                          [](const Request&) -> Reply {
                            core::LocalizeReply reply;
                            reply.hypotheses.resize(33);
                            return reply;
                          })
                  .ok());
  Result<Reply> reply = client->Call(core::LocalizeRequest{}, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const Status& status = std::get<core::LocalizeReply>(*reply).status;
  EXPECT_EQ(status.code(), ErrorCode::kInternal);
  EXPECT_THAT(status.message(), HasSubstr("LocalizeReply.hypotheses has 33 elements"));
}

TEST(FastDdsRequestReply, LocalizeReplyCarriesHypotheses) {
  auto server = MakeTransport(120, "server");
  auto client = MakeTransport(120, "client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(
      server
          ->Serve(Service::kLocalize,
                  [](const Request& request) -> Reply {
                    const auto& localize = std::get<core::LocalizeRequest>(request);
                    core::LocalizeReply reply;
                    reply.hypotheses.push_back({{4, 5}, 0.72});
                    reply.hypotheses.push_back({{}, static_cast<double>(localize.steps.size())});
                    return reply;
                  })
          .ok());
  core::LocalizeRequest request;
  request.map_id = "floor-3";
  request.steps.resize(3);
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const auto& hypotheses = std::get<core::LocalizeReply>(*reply).hypotheses;
  ASSERT_EQ(hypotheses.size(), 2u);
  EXPECT_EQ(hypotheses[0].junction_ids, (std::vector<uint64_t>{4, 5}));
  EXPECT_EQ(hypotheses[0].weight, 0.72);
  EXPECT_EQ(hypotheses[1].weight, 3.0);
}

TEST(FastDdsRequestReply, RequestBeyondTheIdlBoundsIsRefusedWithoutSending) {
  auto client = MakeTransport(121, "client");
  ASSERT_TRUE(client);
  core::MapQueryRequest request = StatusQuery(1);
  request.map_id = std::string(65, 'm');
  const auto start = std::chrono::steady_clock::now();
  Result<Reply> reply = client->Call(request, 2s);
  EXPECT_EQ(reply.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(reply.status().message(), HasSubstr("MapQueryRequest.map_id"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST(FastDdsRequestReply, SlowHandlerRunsOnceThoughTheCallerResends) {
  std::atomic<int> handled{0};
  auto server = MakeTransport(123, "server");
  auto client = MakeTransport(123, "client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kMapQuery,
                          [&](const Request& request) {
                            ++handled;
                            // Longer than two re-send periods: the caller sends three copies.
                            std::this_thread::sleep_for(450ms);
                            return EchoEntityId(request);
                          })
                  .ok());
  Result<Reply> reply = client->Call(StatusQuery(5), 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(std::get<core::MapQueryReply>(*reply).keyframes_total, 5u);
  std::this_thread::sleep_for(200ms);  // let the duplicates reach the server
  EXPECT_EQ(handled.load(), 1);
}

TEST(FastDdsRequestReply, SecondServerForAServiceIsRefused) {
  auto server = MakeTransport(122, "server");
  ASSERT_TRUE(server);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());
  EXPECT_EQ(server->Serve(Service::kMapQuery, EchoEntityId).code(), ErrorCode::kFailedPrecondition);
}

}  // namespace
}  // namespace placegraph::transport::fastdds
