// Conformance of one vendor's transport alone, once per vendor: enums outside the IDL, second
// subscriptions, history release, client ids, the vendors' handler thread rules and teardown.
// Part of transport_pub_sub_test (same binary, domains and run names).
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/participant_interface.h"
#include "service/transport/testing/test_messages.h"
#include "service/transport/testing/test_transport.h"

namespace placegraph::transport::testing {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

// Cases about one transport, once per vendor.
class OneVendor : public ::testing::TestWithParam<Vendor> {
 protected:
  std::unique_ptr<DdsTransport> Transport(const std::string& name) {
    return MakeTransport(GetParam(), Domain(0), name);
  }
};

// A peer writing the wire type directly, as a newer or broken one might: Fast DDS writes any enum
// value. A Fast DDS reader takes the sample and the transport drops and counts it; Cyclone checks
// enum values while deserializing and drops the sample itself, as it does over-bound ones.
TEST_P(OneVendor, SampleWithAnEnumOutsideTheIdlIsDroppedAndCounted) {
  Inbox<core::Reject> inbox;
  auto robot = Transport("robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Subscribe(Topic::kRejects, inbox.Handler()).ok());
  TransportOptions options;
  options.domain_id = Domain(0);
  options.require_loopback = true;
  auto peer = CreateParticipant(Vendor::kFastDds, options);
  ASSERT_TRUE(peer.ok()) << peer.status().ToString();
  auto writer = (*peer)->CreateWriter(
      {TopicName(Topic::kRejects), WireIndexOf(Topic::kRejects), QosOf(QosClass::kFeedback, 1)});
  ASSERT_TRUE(writer.ok());
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while ((*writer)->MatchedReaders() < 1) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    std::this_thread::sleep_for(5ms);
  }
  core::Reject unknown_reason;
  unknown_reason.reason = static_cast<core::RejectReason>(99);
  core::Reject known_reason;
  known_reason.reason = core::RejectReason::kBadScan;
  // A Cyclone reader may miss what a Fast DDS writer sends right after matching (see PubSub).
  int pairs = 0;
  while (pairs < 15 && !inbox.WaitFor(1, pairs == 0 ? 0ms : 400ms)) {
    ASSERT_TRUE((*writer)->Write(&unknown_reason, {}).ok());
    ASSERT_TRUE((*writer)->Write(&known_reason, {}).ok());
    ++pairs;
  }
  ASSERT_TRUE(inbox.WaitFor(1));
  std::this_thread::sleep_for(50ms);
  for (const core::Reject& reject : inbox.messages()) {
    EXPECT_EQ(reject.reason, core::RejectReason::kBadScan);
  }
  if (GetParam() == Vendor::kFastDds) {
    EXPECT_EQ(pairs, 1);
    EXPECT_EQ(inbox.size(), 1u);
    EXPECT_EQ(robot->DroppedSamples(Topic::kRejects), 1u);
  } else {
    EXPECT_EQ(robot->DroppedSamples(Topic::kRejects), 0u);
  }
}

TEST_P(OneVendor, SecondSubscriptionToATopicIsRefused) {
  Inbox<core::Scan> inbox;
  auto transport = Transport("service");
  ASSERT_TRUE(transport);
  ASSERT_TRUE(transport->Subscribe(Topic::kScans, inbox.Handler()).ok());
  EXPECT_EQ(transport->Subscribe(Topic::kScans, inbox.Handler()).code(),
            ErrorCode::kFailedPrecondition);
}

TEST_P(OneVendor, ReleasingAHistoryTwiceOrBeforeAnyWriteIsFine) {
  auto robot = Transport("robot");
  ASSERT_TRUE(robot);
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kScans).ok());  // no writer yet
  ASSERT_TRUE(robot->Publish(MakeKeyframe(1, 1)).ok());
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());  // nothing written since
  EXPECT_TRUE(robot->Publish(MakeKeyframe(2, 1)).ok());
}

TEST_P(OneVendor, ClientIdNamesTheVendorAndDiffersPerTransport) {
  auto first = Transport("first");
  auto second = Transport("second");
  ASSERT_TRUE(first && second);
  // The participant's GUID prefix (12 bytes) for Fast DDS, its whole GUID (16) for Cyclone.
  const std::string prefix = GetParam() == Vendor::kFastDds ? "fastdds-" : "cyclonedds-";
  EXPECT_THAT(first->client_id(), ::testing::StartsWith(prefix));
  EXPECT_EQ(first->client_id().size(), prefix.size() + (GetParam() == Vendor::kFastDds ? 24 : 32));
  EXPECT_NE(first->client_id(), second->client_id());
}

// Fast DDS 2.9 deadlocks creating an entity on its own receive thread: refused, not hung.
TEST_P(OneVendor, StartingANewTopicFromAHandlerFollowsTheVendorsThreadRule) {
  Inbox<core::Ack> acks;
  auto robot = Transport("robot");
  auto service = Transport("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(robot->Subscribe(Topic::kAcks, acks.Handler()).ok());
  std::atomic<int> refused{0};
  ASSERT_TRUE(service
                  ->Subscribe(Topic::kKeyframes,
                              [&](TopicMessage message) {
                                const auto& keyframe = std::get<core::Keyframe>(message);
                                const Status status = service->Advertise(Topic::kAcks);
                                if (status.code() == ErrorCode::kFailedPrecondition &&
                                    status.message().find("Advertise") != std::string::npos) {
                                  ++refused;
                                  return;
                                }
                                ASSERT_TRUE(status.ok()) << status.ToString();
                                ASSERT_TRUE(WaitForReaders(*service, Topic::kAcks, 1));
                                EXPECT_TRUE(service
                                                ->Publish(core::Ack{keyframe.map_id,
                                                                    keyframe.robot_id,
                                                                    keyframe.keyframe_id, 1})
                                                .ok());
                              })
                  .ok());
  ASSERT_TRUE(robot->Publish(MakeKeyframe(5, 1)).ok());
  if (GetParam() == Vendor::kFastDds) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (refused == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(5ms);
    }
    EXPECT_EQ(refused.load(), 1);
    // Outside the handler the same call creates the writer as usual.
    EXPECT_TRUE(service->Publish(core::Ack{}).ok());
    EXPECT_EQ(service->Call(core::MapQueryRequest{}, 10ms).status().code(), ErrorCode::kTimeout);
  } else {
    ASSERT_TRUE(acks.WaitFor(1));
    EXPECT_EQ(acks.messages()[0].last_keyframe_id, 5u);
    EXPECT_EQ(refused.load(), 0);
  }
}

TEST_P(OneVendor, NoHandlerRunsAfterTheTransportIsDestroyed) {
  std::atomic<int> calls{0};
  auto robot = Transport("robot");
  auto service = Transport("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kScans, [&](TopicMessage) { ++calls; }).ok());
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    core::Scan scan;
    scan.map_id = "floor-3";
    scan.robot_id = "robot-a";
    scan.ranges_m.assign(720, 2.0f);
    scan.qualities.assign(720, 40.0f);
    while (!stop) {
      robot->Publish(scan);
      ++scan.scan_id;
      std::this_thread::sleep_for(1ms);
    }
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (calls < 5 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ASSERT_GE(calls.load(), 5);
  service.reset();
  const int after_destruction = calls;
  std::this_thread::sleep_for(100ms);
  stop = true;
  publisher.join();
  EXPECT_EQ(calls.load(), after_destruction);
}

INSTANTIATE_TEST_SUITE_P(Vendors, OneVendor, EveryVendor(), SingleName);

}  // namespace
}  // namespace placegraph::transport::testing
