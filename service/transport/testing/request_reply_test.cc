// Request/reply conformance of both vendors' transports in one process over loopback UDP: every
// case runs each vendor with itself and across vendors (a client of one calling a server of the
// other), or once per vendor where one transport is enough.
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

TEST_P(RequestReply, ConcurrentCallersEachGetTheirOwnReply) {
  auto server = Server("server");
  auto first = Client("client-1");
  auto second = Client("client-2");
  ASSERT_TRUE(server && first && second);
  EXPECT_NE(first->client_id(), second->client_id());
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());
  // Two transports, two threads each, all calling at once.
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
TEST_P(RequestReply, ReplyBeyondTheIdlBoundsBecomesAnInternalError) {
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
  ASSERT_TRUE(server
                  ->Serve(Service::kRoute,
                          [](const Request&) -> Reply { return core::MapQueryReply{}; })
                  .ok());  // the wrong reply type
  Result<Reply> reply = client->Call(core::LocalizeRequest{}, 3s);
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  const Status& status = std::get<core::LocalizeReply>(*reply).status;
  EXPECT_EQ(status.code(), ErrorCode::kInternal);
  EXPECT_EQ(status.message(), "reply does not fit the IDL: LocalizeReply.hypotheses has 33 "
                              "elements, the IDL allows at most 32");
  Result<Reply> route = client->Call(core::RouteRequest{}, 3s);
  ASSERT_TRUE(route.ok()) << route.status().ToString();
  EXPECT_EQ(std::get<core::RouteReply>(*route).status.message(),
            "the handler answered with another service's reply");
}

TEST_P(RequestReply, SlowHandlerRunsOnceThoughTheCallerResends) {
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

INSTANTIATE_TEST_SUITE_P(Vendors, RequestReply, EveryPair(), PairName);

class OneVendorRequestReply : public ::testing::TestWithParam<Vendor> {
 protected:
  std::unique_ptr<DdsTransport> Transport(const std::string& name) {
    return MakeTransport(GetParam(), Domain(0), name);
  }
};

TEST_P(OneVendorRequestReply, CallWithoutServerTimesOutAfterRoughlyTheTimeout) {
  auto client = Transport("client");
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

TEST_P(OneVendorRequestReply, RequestBeyondTheIdlBoundsIsRefusedWithoutSending) {
  auto client = Transport("client");
  ASSERT_TRUE(client);
  core::MapQueryRequest request = StatusQuery(1);
  request.map_id = std::string(65, 'm');
  const auto start = std::chrono::steady_clock::now();
  Result<Reply> reply = client->Call(request, 2s);
  EXPECT_EQ(reply.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(reply.status().message(),
            "MapQueryRequest.map_id has 65 characters, the IDL allows at most 64");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
}

TEST_P(OneVendorRequestReply, SecondServerForAServiceIsRefused) {
  auto server = Transport("server");
  ASSERT_TRUE(server);
  ASSERT_TRUE(server->Serve(Service::kMapQuery, EchoEntityId).ok());
  const Status second = server->Serve(Service::kMapQuery, EchoEntityId);
  EXPECT_EQ(second.code(), ErrorCode::kFailedPrecondition);
  EXPECT_EQ(second.message(), "a handler already serves map_query");
}

// A raw Fast DDS peer sends a request with an enum outside the IDL, as a newer or broken client
// might: a Fast DDS server answers it with kInvalidArgument naming the field; a Cyclone one never
// sees it (Cyclone drops it while deserializing), so the caller times out and re-sends.
TEST_P(OneVendorRequestReply, RequestWithAnEnumOutsideTheIdlIsAnsweredWithAnError) {
  auto server = Transport("server");
  ASSERT_TRUE(server);
  std::atomic<int> handled{0};
  ASSERT_TRUE(server
                  ->Serve(Service::kMapQuery,
                          [&](const Request& request) {
                            ++handled;
                            return EchoEntityId(request);
                          })
                  .ok());
  TransportOptions options;
  options.domain_id = Domain(0);
  options.require_loopback = true;
  auto peer = CreateParticipant(Vendor::kFastDds, options);
  ASSERT_TRUE(peer.ok()) << peer.status().ToString();
  const EndpointQos qos = QosOf(QosClass::kRequestReply, 1);
  auto writer = (*peer)->CreateWriter({ServiceRequestTopicName(Service::kMapQuery),
                                       RequestWireIndex(Service::kMapQuery), qos});
  ASSERT_TRUE(writer.ok());
  std::mutex mutex;
  std::condition_variable replied;
  std::optional<Status> answer;  // the reply's status, once one came
  auto reader = (*peer)->CreateReader(
      {ServiceReplyTopicName(Service::kMapQuery), ReplyWireIndex(Service::kMapQuery), qos},
      [&](WireMessage message, const Correlation& correlation, const std::string&) {
        if (correlation.client_id != "raw-peer" || correlation.sequence_number != 7) return;
        std::lock_guard<std::mutex> lock(mutex);
        answer = std::get<core::MapQueryReply>(message).status;
        replied.notify_all();
      });
  ASSERT_TRUE(reader.ok());
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while ((*writer)->MatchedReaders() < 1 || (*reader)->MatchedWriters() < 1) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    std::this_thread::sleep_for(5ms);
  }
  core::MapQueryRequest request = StatusQuery(1);
  request.kind = static_cast<core::MapQueryKind>(99);
  for (int sent = 0; sent < 5; ++sent) {
    ASSERT_TRUE((*writer)->Write(&request, Correlation{"raw-peer", 7}).ok());
    std::unique_lock<std::mutex> lock(mutex);
    if (replied.wait_for(lock, 200ms, [&] { return answer.has_value(); })) break;
  }
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(handled.load(), 0);
  if (GetParam() == Vendor::kFastDds) {
    ASSERT_TRUE(answer.has_value());
    EXPECT_EQ(answer->code(), ErrorCode::kInvalidArgument);
    EXPECT_EQ(answer->message(),
              "request could not be read: MapQueryRequest.kind has value 99, outside the IDL enum "
              "(0..5)");
  } else {
    EXPECT_FALSE(answer.has_value());
  }
}

INSTANTIATE_TEST_SUITE_P(Vendors, OneVendorRequestReply, EveryVendor(), SingleName);

}  // namespace
}  // namespace placegraph::transport::testing
