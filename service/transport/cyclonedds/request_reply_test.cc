// Request/reply through real transports in one process, every case Cyclone to Cyclone and across
// vendors (a Fast DDS client calling a Cyclone server and the other way round).
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/cyclonedds/cyclonedds_transport.h"
#include "service/transport/cyclonedds/test_transport.h"
#include "service/transport/fastdds/test_messages.h"

namespace placegraph::transport::cyclonedds {
namespace {

using ::testing::HasSubstr;
using testing::MakeTransport;
using testing::VendorPair;
using namespace std::chrono_literals;

constexpr int kDomain = 151;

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

class CycloneRequestReply : public ::testing::TestWithParam<VendorPair> {
 protected:
  std::unique_ptr<TransportInterface> Client(const std::string& name) {
    return MakeTransport(GetParam().sender, kDomain, name);
  }
  std::unique_ptr<TransportInterface> Server(const std::string& name) {
    return MakeTransport(GetParam().receiver, kDomain, name);
  }
  // For cases about the serving side alone: the Fast DDS adapter's own tests cover its server.
  bool ServerIsFastDds() const { return GetParam().receiver == Vendor::kFastDds; }
};

TEST_P(CycloneRequestReply, ConcurrentCallersEachGetTheirOwnReply) {
  auto server = Server("server");
  auto first = Client("client-1");
  auto second = Client("client-2");
  ASSERT_TRUE(server && first && second);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());
  std::vector<std::thread> callers;
  std::vector<int> answered(4, 0);
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&, c] {
      TransportInterface& client = c % 2 == 0 ? *first : *second;
      for (uint64_t i = 0; i < 20; ++i) {
        const uint64_t tag = c * 1000 + i;
        Result<Reply> reply = client.Call(StatusQuery(tag), 3s);
        if (reply.ok() && std::get<core::MapQueryReply>(*reply).keyframes_total == tag) {
          ++answered[c];
        }
      }
    });
  }
  for (std::thread& caller : callers) caller.join();
  for (int c = 0; c < 4; ++c) EXPECT_EQ(answered[c], 20) << "caller " << c;
}

TEST_P(CycloneRequestReply, MegabyteMapQueryReplyArrivesIntact) {
  const core::MapQueryReply big = fastdds::testing::MakeMapQueryReply(400);  // ~1 MB on the wire
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, [&](const Request&) -> Reply { return big; }).ok());
  Result<Reply> reply = client->Call(StatusQuery(1), 5s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  fastdds::testing::ExpectSameMapQueryReply(big, std::get<core::MapQueryReply>(*reply));
}

TEST_P(CycloneRequestReply, LocalizeRequestAndReplyCarryTheirSequences) {
  auto server = Server("server");
  auto client = Client("client");
  ASSERT_TRUE(server && client);
  ASSERT_TRUE(server
                  ->Serve(Service::kLocalize,
                          [](const Request& request) -> Reply {
                            const auto& localize = std::get<core::LocalizeRequest>(request);
                            core::LocalizeReply reply;
                            reply.hypotheses.push_back({{4, 5}, 0.72});
                            double objects = 0;
                            for (const auto& step : localize.steps) objects += step.objects.size();
                            reply.hypotheses.push_back({{}, objects});
                            reply.hypotheses.push_back(
                                {{}, static_cast<double>(localize.steps.at(1).objects.at(0).visibility)});
                            return reply;
                          })
                  .ok());
  core::LocalizeRequest request;
  request.map_id = "floor-3";
  request.steps.resize(3);
  request.steps[1].objects.push_back({56, 1.5f, 2.5f, -1});
  request.steps[2].objects.resize(2);
  Result<Reply> reply = client->Call(request, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const auto& hypotheses = std::get<core::LocalizeReply>(*reply).hypotheses;
  ASSERT_EQ(hypotheses.size(), 3u);
  EXPECT_EQ(hypotheses[0].junction_ids, (std::vector<uint64_t>{4, 5}));
  EXPECT_EQ(hypotheses[0].weight, 0.72);
  EXPECT_EQ(hypotheses[1].weight, 3.0);
  EXPECT_EQ(hypotheses[2].weight, -1.0);
}

TEST_P(CycloneRequestReply, ServerErrorAndRouteStepsReachTheCaller) {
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
  request.to_id = 4;
  Result<Reply> found = client->Call(request, 3s);
  ASSERT_TRUE(found.ok()) << found.status().ToString();
  const auto& route = std::get<core::RouteReply>(*found);
  EXPECT_TRUE(route.status.ok());
  EXPECT_EQ(route.length_m, 12.5);
  ASSERT_EQ(route.steps.size(), 1u);
  EXPECT_EQ(route.steps[0].kind, core::NodeKind::kJunction);
  EXPECT_EQ(route.steps[0].instruction, "turn left at the T junction");
}

TEST_P(CycloneRequestReply, ReplyBeyondTheIdlBoundsBecomesAnInternalError) {
  if (ServerIsFastDds()) GTEST_SKIP() << "covered by fastdds_request_reply_test";
  auto server = Server("server");
  auto client = Client("client");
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

TEST_P(CycloneRequestReply, SlowHandlerRunsOnceThoughTheCallerResends) {
  if (ServerIsFastDds()) GTEST_SKIP() << "covered by fastdds_request_reply_test";
  std::atomic<int> handled{0};
  auto server = Server("server");
  auto client = Client("client");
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

INSTANTIATE_TEST_SUITE_P(Vendors, CycloneRequestReply, testing::PairsWithCyclone(),
                         testing::PairName);

TEST(CycloneDdsRequestReply, CallWithoutServerTimesOutAfterRoughlyTheTimeout) {
  auto client = MakeTransport(Vendor::kCycloneDds, kDomain, "client");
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

TEST(CycloneDdsRequestReply, RequestBeyondTheIdlBoundsIsRefusedWithoutSending) {
  auto client = MakeTransport(Vendor::kCycloneDds, kDomain, "client");
  ASSERT_TRUE(client);
  core::MapQueryRequest request = StatusQuery(1);
  request.map_id = std::string(65, 'm');
  const auto start = std::chrono::steady_clock::now();
  Result<Reply> reply = client->Call(request, 2s);
  EXPECT_EQ(reply.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(reply.status().message(), HasSubstr("MapQueryRequest.map_id"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST(CycloneDdsRequestReply, SecondServerForAServiceIsRefused) {
  auto server = MakeTransport(Vendor::kCycloneDds, kDomain, "server");
  ASSERT_TRUE(server);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());
  EXPECT_EQ(server->Serve(Service::kMapQuery, EchoEntityId).code(), ErrorCode::kFailedPrecondition);
}

}  // namespace
}  // namespace placegraph::transport::cyclonedds
