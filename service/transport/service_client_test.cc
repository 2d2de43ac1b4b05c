#include "service/transport/service_client.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

using Clock = std::chrono::steady_clock;

// A service that answers only the `answer_from`-th copy of each request it is sent (the earlier
// ones lost, as a first request is while the service's reader has not matched the writer yet).
struct LossyService {
  explicit LossyService(int answer_from) : answer_from(answer_from) {}
  Status Send(ServiceClient& client, uint64_t sequence) {
    if (++sends < answer_from) return Status::Ok();
    client.OnReply(sequence, Reply(core::MapQueryReply{}));
    return Status::Ok();
  }
  const int answer_from;
  std::atomic<int> sends{0};
};

TEST(ServiceClientTest, AnswersAtOnceWhenTheFirstRequestArrives) {
  ServiceClient client("map_query", [] { return true; });
  LossyService service(1);
  const uint64_t sequence = client.NextSequence();
  Result<Reply> reply = client.Call(sequence, [&] { return service.Send(client, sequence); },
                                    std::chrono::seconds(2));
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(service.sends.load(), 1);
}

TEST(ServiceClientTest, ResendsALostFirstRequestSoonerThanTheSteadyPeriod) {
  ServiceClient client("map_query", [] { return true; });
  LossyService service(3);  // the first two copies are lost
  const uint64_t sequence = client.NextSequence();
  const auto start = Clock::now();
  Result<Reply> reply = client.Call(sequence, [&] { return service.Send(client, sequence); },
                                    std::chrono::seconds(2));
  const auto took = Clock::now() - start;
  ASSERT_TRUE(reply.ok()) << reply.status().ToString();
  EXPECT_EQ(service.sends.load(), 3);
  // Re-sent after 10 and then 20 ms: far less than one steady period, even on a busy machine.
  EXPECT_LT(took, ServiceClient::kResendPeriod);
}

TEST(ServiceClientTest, ResendsNoFasterThanTheSteadyPeriodOnceBackedOff) {
  ServiceClient client("map_query", [] { return true; });
  LossyService service(1000);  // never answers
  const uint64_t sequence = client.NextSequence();
  Result<Reply> reply = client.Call(sequence, [&] { return service.Send(client, sequence); },
                                    std::chrono::milliseconds(1000));
  EXPECT_EQ(reply.status().code(), ErrorCode::kTimeout);
  // 10 + 20 + 40 + 80 + 160 ms, then every 200 ms: 9 copies in a second, not one per 10 ms.
  EXPECT_GE(service.sends.load(), 6);
  EXPECT_LE(service.sends.load(), 10);
}

TEST(ServiceClientTest, TimesOutWhenNeverMatched) {
  ServiceClient client("map_query", [] { return false; });
  int sends = 0;
  Result<Reply> reply = client.Call(client.NextSequence(), [&] { ++sends; return Status::Ok(); },
                                    std::chrono::milliseconds(50));
  EXPECT_EQ(reply.status().code(), ErrorCode::kTimeout);
  EXPECT_NE(reply.status().message().find("map_query"), std::string::npos);
  EXPECT_EQ(sends, 0);
}

}  // namespace
}  // namespace placegraph::transport
