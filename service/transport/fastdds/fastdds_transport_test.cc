// Publish/subscribe through two real Fast DDS transports in one process (loopback UDP: the
// loopback profile turns intra-process delivery off). Each test has its own domain id; inboxes
// are declared before the transports because handlers write into them until those are gone.
#include "service/transport/fastdds/fastdds_transport.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/fastdds/endpoint_qos.h"
#include "service/transport/fastdds/participant.h"
#include "service/transport/fastdds/test_messages.h"
#include "service/transport/fastdds/test_transport.h"
#include "service/transport/fastdds/wire_types.h"

namespace placegraph::transport::fastdds {
namespace {

using ::testing::HasSubstr;
using testing::Inbox;
using testing::MakeTransport;
using testing::WaitForReaders;
using namespace std::chrono_literals;

// Publishes a keyframe of `landmarks` landmarks (40 bytes each with descriptors) from one
// transport and expects another to receive it field for field.
void ExpectKeyframeArrivesExactly(int domain_id, size_t landmarks) {
  Inbox<core::Keyframe> inbox;
  auto robot = MakeTransport(domain_id, "robot");
  auto service = MakeTransport(domain_id, "service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  const core::Keyframe sent = testing::MakeKeyframe(7, landmarks);
  ASSERT_TRUE(robot->Publish(sent).ok());
  ASSERT_TRUE(inbox.WaitFor(1, 8s));
  testing::ExpectSameKeyframe(sent, inbox.messages().at(0));
}

TEST(FastDdsTransport, KeyframeWithEveryFieldArrivesExactly) {
  ExpectKeyframeArrivesExactly(100, 200);
}

TEST(FastDdsTransport, LargestKeyframeTheIdlAllowsArrivesInFragments) {
  ExpectKeyframeArrivesExactly(101, 100000);  // 4 MB, some 60 UDP datagrams
}

TEST(FastDdsTransport, OverBoundIdIsRefusedAndNeverArrives) {
  Inbox<core::Keyframe> inbox;
  auto robot = MakeTransport(102, "robot");
  auto service = MakeTransport(102, "service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  core::Keyframe bad = testing::MakeKeyframe(1, 3);
  bad.robot_id = std::string(65, 'x');
  const Status refused = robot->Publish(bad);
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(refused.message(), HasSubstr("Keyframe.robot_id"));
  // Reliable and ordered: once the good sample is in, the refused one would have been before it.
  ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(2, 3)).ok());
  ASSERT_TRUE(inbox.WaitFor(1));
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].keyframe_id, 2u);
}

TEST(FastDdsTransport, LateSubscriberReceivesIngestAndMapEventsPublishedBefore) {
  Inbox<core::Keyframe> keyframes;
  Inbox<core::MapEvent> events;
  auto robot = MakeTransport(103, "robot");
  ASSERT_TRUE(robot);
  for (uint64_t id = 1; id <= 5; ++id)
    ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(id, 2)).ok());
  ASSERT_TRUE(robot
                  ->Publish(core::MapEvent{"floor-3", 1, core::EntityKind::kPlace, 4,
                                           core::EventKind::kCreated, 0, "place 4"})
                  .ok());
  auto late = MakeTransport(103, "late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, keyframes.Handler()).ok());
  ASSERT_TRUE(late->Subscribe(Topic::kMapEvents, events.Handler()).ok());
  ASSERT_TRUE(keyframes.WaitFor(5));
  ASSERT_TRUE(events.WaitFor(1));
  for (uint64_t i = 0; i < 5; ++i) EXPECT_EQ(keyframes.messages()[i].keyframe_id, i + 1);
  EXPECT_EQ(events.messages()[0].detail, "place 4");
}

TEST(FastDdsTransport, ReleasedHistoryIsNotReplayedToALateSubscriber) {
  Inbox<core::Keyframe> inbox;
  auto robot = MakeTransport(104, "robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(1, 1)).ok());
  ASSERT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());
  ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(2, 1)).ok());
  auto late = MakeTransport(104, "late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  ASSERT_TRUE(inbox.WaitFor(1));
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].keyframe_id, 2u);
}

TEST(FastDdsTransport, RejectReachesAMatchedSubscriberWithItsReason) {
  Inbox<core::Reject> inbox;
  auto service = MakeTransport(105, "service");
  auto robot = MakeTransport(105, "robot");
  ASSERT_TRUE(service && robot);
  EXPECT_EQ(service->MatchedReaders(Topic::kRejects), 0);  // no writer yet
  ASSERT_TRUE(robot->Subscribe(Topic::kRejects, inbox.Handler()).ok());
  ASSERT_TRUE(service->Advertise(Topic::kRejects).ok());
  ASSERT_TRUE(WaitForReaders(*service, Topic::kRejects, 1));
  core::Reject reject{"floor-3",
                      "robot-a",
                      core::SampleKind::kScan,
                      12,
                      core::RejectReason::kBadScan,
                      "ranges and qualities differ in length"};
  ASSERT_TRUE(service->Publish(reject).ok());
  ASSERT_TRUE(inbox.WaitFor(1));
  EXPECT_EQ(inbox.messages()[0].reason, core::RejectReason::kBadScan);
  EXPECT_EQ(inbox.messages()[0].kind, core::SampleKind::kScan);
  EXPECT_EQ(inbox.messages()[0].message, reject.message);
}

TEST(FastDdsTransport, SampleWithAnEnumOutsideTheIdlIsDroppedAndCounted) {
  Inbox<core::Reject> inbox;
  auto robot = MakeTransport(110, "robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Subscribe(Topic::kRejects, inbox.Handler()).ok());
  // A peer that writes the wire type directly, as a newer or broken one might.
  TransportOptions options;
  options.domain_id = 110;
  options.require_loopback = true;
  auto peer = Participant::Create(options);
  ASSERT_TRUE(peer.ok()) << peer.status().ToString();
  auto writer = (*peer)->CreateWriter(TopicName(Topic::kRejects), TypeSupportOf<core::Reject>(),
                                      WriterQos(QosClass::kFeedback, 1));
  ASSERT_TRUE(writer.ok());
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  while ((*writer)->get_publication_matched_status(matched), matched.current_count < 1) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    std::this_thread::sleep_for(5ms);
  }
  msg::Reject unknown_reason;
  unknown_reason.reason(static_cast<msg::RejectReason>(99));
  ASSERT_TRUE((*writer)->write(&unknown_reason));
  msg::Reject known_reason;
  known_reason.reason(msg::REJECT_BAD_SCAN);
  ASSERT_TRUE((*writer)->write(&known_reason));
  ASSERT_TRUE(inbox.WaitFor(1));
  std::this_thread::sleep_for(50ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].reason, core::RejectReason::kBadScan);
  EXPECT_EQ(robot->DroppedSamples(Topic::kRejects), 1u);
}

TEST(FastDdsTransport, SecondSubscriptionToATopicIsRefused) {
  Inbox<core::Scan> inbox;
  auto transport = MakeTransport(106, "service");
  ASSERT_TRUE(transport);
  ASSERT_TRUE(transport->Subscribe(Topic::kScans, inbox.Handler()).ok());
  EXPECT_EQ(transport->Subscribe(Topic::kScans, inbox.Handler()).code(),
            ErrorCode::kFailedPrecondition);
}

TEST(FastDdsTransport, HandlerMayPublishOnAnAdvertisedTopic) {
  Inbox<core::Ack> acks;
  auto robot = MakeTransport(107, "robot");
  auto service = MakeTransport(107, "service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(robot->Subscribe(Topic::kAcks, acks.Handler()).ok());
  ASSERT_TRUE(service->Advertise(Topic::kAcks).ok());
  ASSERT_TRUE(WaitForReaders(*service, Topic::kAcks, 1));
  ASSERT_TRUE(service
                  ->Subscribe(Topic::kKeyframes,
                              [&](TopicMessage message) {
                                const auto& keyframe = std::get<core::Keyframe>(message);
                                EXPECT_TRUE(
                                    service
                                        ->Publish(core::Ack{keyframe.map_id, keyframe.robot_id,
                                                            keyframe.keyframe_id, 1})
                                        .ok());
                              })
                  .ok());
  ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(5, 1)).ok());
  ASSERT_TRUE(acks.WaitFor(1));
  EXPECT_EQ(acks.messages()[0].last_keyframe_id, 5u);
}

TEST(FastDdsTransport, PublishingOnANewTopicFromAHandlerIsRefusedInsteadOfDeadlocking) {
  std::atomic<int> refused{0};
  Inbox<core::Keyframe> inbox;
  auto robot = MakeTransport(109, "robot");
  auto service = MakeTransport(109, "service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service
                  ->Subscribe(Topic::kKeyframes,
                              [&](TopicMessage message) {
                                const Status status = service->Publish(core::Ack{});
                                if (status.code() == ErrorCode::kFailedPrecondition &&
                                    status.message().find("Advertise") != std::string::npos) {
                                  ++refused;
                                }
                                inbox.Handler()(std::move(message));
                              })
                  .ok());
  ASSERT_TRUE(robot->Publish(testing::MakeKeyframe(1, 1)).ok());
  ASSERT_TRUE(inbox.WaitFor(1));
  EXPECT_EQ(refused.load(), 1);
  // Outside the handler the same publish creates its writer as usual.
  EXPECT_TRUE(service->Publish(core::Ack{}).ok());
}

TEST(FastDdsTransport, NoHandlerRunsAfterTheTransportIsDestroyed) {
  std::atomic<int> calls{0};
  auto robot = MakeTransport(108, "robot");
  auto service = MakeTransport(108, "service");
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

}  // namespace
}  // namespace placegraph::transport::fastdds
