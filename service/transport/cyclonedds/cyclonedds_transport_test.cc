// Publish/subscribe through real transports in one process, every case Cyclone to Cyclone and
// across vendors (Fast DDS <-> Cyclone over loopback UDP: @final types, XCDR1 both ways). Cases
// share the binary's domain one after another; inboxes are declared before the transports because
// handlers write into them until those are gone.
#include "service/transport/cyclonedds/cyclonedds_transport.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/cyclonedds/test_transport.h"
#include "service/transport/fastdds/test_messages.h"

namespace placegraph::transport::cyclonedds {
namespace {

using ::testing::HasSubstr;
using testing::Inbox;
using testing::MakeTransport;
using testing::VendorPair;
using testing::WaitForReaders;
using namespace std::chrono_literals;
namespace messages = fastdds::testing;

constexpr int kDomain = 150;

class CyclonePubSub : public ::testing::TestWithParam<VendorPair> {
 protected:
  // Publishes `message` every 400 ms until `inbox` holds one message (at most 6 s) and returns
  // how many publishes that took. A Cyclone VOLATILE reader takes samples of a writer of another
  // vendor only once it has itself matched that writer; the writer may match first and send
  // before (Cyclone's proxy_writer_add_connection starts such a reader "in sync"), so a sample
  // written right after WaitForReaders may be lost. The daemon re-sends acks every second;
  // callers re-send requests every 200 ms. The other way round the first sample can come a
  // heartbeat (100 ms) late, but it comes.
  template <typename Core>
  int PublishUntilReceived(TransportInterface& sender, const Core& message, Inbox<Core>& inbox) {
    for (int published = 1; published <= 15; ++published) {
      EXPECT_TRUE(sender.Publish(message).ok());
      if (inbox.WaitFor(1, 400ms)) return published;
    }
    return 0;
  }
  // A keyframe of `landmarks` landmarks (40 bytes each with descriptors) arrives field for field.
  void ExpectKeyframeArrivesExactly(size_t landmarks) {
    Inbox<core::Keyframe> inbox;
    auto robot = Sender("robot");
    auto service = Receiver("service");
    ASSERT_TRUE(robot && service);
    ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
    const core::Keyframe sent = messages::MakeKeyframe(7, landmarks);
    ASSERT_TRUE(robot->Publish(sent).ok());
    ASSERT_TRUE(inbox.WaitFor(1, 8s));
    messages::ExpectSameKeyframe(sent, inbox.messages().at(0));
  }
  bool FirstSampleMayBeLost() const {
    return GetParam().sender == Vendor::kFastDds && GetParam().receiver == Vendor::kCycloneDds;
  }

  std::unique_ptr<TransportInterface> Sender(const std::string& name) {
    return MakeTransport(GetParam().sender, kDomain, name);
  }
  std::unique_ptr<TransportInterface> Receiver(const std::string& name) {
    return MakeTransport(GetParam().receiver, kDomain, name);
  }
};

TEST_P(CyclonePubSub, KeyframeWithEveryFieldArrivesExactly) { ExpectKeyframeArrivesExactly(200); }

TEST_P(CyclonePubSub, LargestKeyframeTheIdlAllowsArrivesExactly) {
  ExpectKeyframeArrivesExactly(100000);  // 4 MB, in fragments
}

TEST_P(CyclonePubSub, DetectionsScansAndLoopClosuresArriveExactly) {
  Inbox<core::DetectionSet> detections;
  Inbox<core::Scan> scans;
  Inbox<core::LoopClosure> closures;
  auto robot = Sender("robot");
  auto service = Receiver("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kDetections, detections.Handler()).ok());
  ASSERT_TRUE(service->Subscribe(Topic::kScans, scans.Handler()).ok());
  ASSERT_TRUE(service->Subscribe(Topic::kLoopClosures, closures.Handler()).ok());
  core::DetectionSet set{"floor-3", "robot-a", 7, 11, {}};
  set.detections.push_back({12, 0.75f, 0.5f, 0.25f, 0.125f, 0.0625f, -0.5f});
  set.detections.push_back({79, 1.0f, 0.f, 1.f, 0.5f, 0.5f, 0.25f});
  core::Scan scan;
  scan.map_id = "floor-3";
  scan.robot_id = "robot-a";
  scan.scan_id = 3;
  scan.angle_min_rad = -1.5f;
  scan.ranges_m = {1.f, 2.5f, 4.f};
  scan.qualities = {10.f, 20.f, 30.f};
  core::LoopClosure closure{"floor-3", "robot-a", 9, "robot-b", 2, core::Pose::Planar(1, 2, 3),
                            0.875f};
  ASSERT_TRUE(robot->Publish(set).ok());
  ASSERT_TRUE(robot->Publish(scan).ok());
  ASSERT_TRUE(robot->Publish(closure).ok());
  ASSERT_TRUE(detections.WaitFor(1, 8s) && scans.WaitFor(1) && closures.WaitFor(1));
  const core::DetectionSet got = detections.messages()[0];
  ASSERT_EQ(got.detections.size(), 2u);
  EXPECT_EQ(got.detections[1].class_id, 79);
  EXPECT_EQ(got.detections[0].bearing_rad, -0.5f);
  EXPECT_EQ(scans.messages()[0].qualities, scan.qualities);
  EXPECT_EQ(scans.messages()[0].angle_min_rad, -1.5f);
  EXPECT_EQ(closures.messages()[0].matched_robot_id, "robot-b");
  messages::ExpectSamePose(closures.messages()[0].relative_pose, closure.relative_pose);
}

// Cyclone serves late joiners from the durability_service history (KEEP_LAST 1 unless set):
// every sample must arrive, not only the last.
TEST_P(CyclonePubSub, LateSubscriberReceivesEveryIngestSampleAndMapEventPublishedBefore) {
  Inbox<core::Keyframe> keyframes;
  Inbox<core::MapEvent> events;
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  for (uint64_t id = 1; id <= 5; ++id) {
    ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(id, 2)).ok());
  }
  for (uint64_t seq = 1; seq <= 3; ++seq) {
    ASSERT_TRUE(robot
                    ->Publish(core::MapEvent{"floor-3", seq, core::EntityKind::kPlace, seq,
                                             core::EventKind::kCreated, 0,
                                             "place " + std::to_string(seq)})
                    .ok());
  }
  auto late = Receiver("late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, keyframes.Handler()).ok());
  ASSERT_TRUE(late->Subscribe(Topic::kMapEvents, events.Handler()).ok());
  ASSERT_TRUE(keyframes.WaitFor(5, 8s)) << keyframes.size();
  ASSERT_TRUE(events.WaitFor(3)) << events.size();
  for (uint64_t i = 0; i < 5; ++i) EXPECT_EQ(keyframes.messages()[i].keyframe_id, i + 1);
  EXPECT_EQ(events.messages()[2].detail, "place 3");
}

TEST_P(CyclonePubSub, ReleasedHistoryIsNotReplayedToALateSubscriber) {
  Inbox<core::Keyframe> inbox;
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(1, 1)).ok());
  ASSERT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(2, 1)).ok());
  auto late = Receiver("late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  ASSERT_TRUE(inbox.WaitFor(1, 8s));
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].keyframe_id, 2u);
}

// What the service does not acknowledge itself leaves a robot's history once DDS delivered it:
// kept while no reader is matched (a restarted service needs it), dropped once every reader has it.
TEST_P(CyclonePubSub, DeliveredHistoryIsReleasedAndUndeliveredHistoryKept) {
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(1, 1)).ok());
  Result<bool> alone = robot->ReleaseDeliveredHistory(Topic::kKeyframes, 100ms);
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();
  EXPECT_FALSE(*alone) << "no reader is matched, so the sample must wait for one";

  Inbox<core::Keyframe> service_inbox;
  auto service = Receiver("service");
  ASSERT_TRUE(service);
  ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, service_inbox.Handler()).ok());
  ASSERT_TRUE(service_inbox.WaitFor(1, 8s)) << "the kept sample reaches the reader that joins late";
  bool released = false;  // its acknowledgement follows a heartbeat (100 ms)
  for (int attempt = 0; attempt < 20 && !released; ++attempt) {
    Result<bool> r = robot->ReleaseDeliveredHistory(Topic::kKeyframes, 500ms);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    released = *r;
  }
  EXPECT_TRUE(released);

  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(2, 1)).ok());
  Inbox<core::Keyframe> late_inbox;
  auto late = Receiver("late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, late_inbox.Handler()).ok());
  ASSERT_TRUE(late_inbox.WaitFor(1, 8s));
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(late_inbox.size(), 1u) << "the delivered sample was released";
  EXPECT_EQ(late_inbox.messages()[0].keyframe_id, 2u);
}

TEST_P(CyclonePubSub, RejectReachesAMatchedSubscriberWithItsReason) {
  Inbox<core::Reject> inbox;
  auto service = Sender("service");
  auto robot = Receiver("robot");
  ASSERT_TRUE(service && robot);
  EXPECT_EQ(service->MatchedReaders(Topic::kRejects), 0);  // no writer yet
  ASSERT_TRUE(robot->Subscribe(Topic::kRejects, inbox.Handler()).ok());
  ASSERT_TRUE(service->Advertise(Topic::kRejects).ok());
  ASSERT_TRUE(WaitForReaders(*service, Topic::kRejects, 1));
  core::Reject reject{"floor-3", "robot-a", core::SampleKind::kScan, 12,
                      core::RejectReason::kBadScan, std::string(256, 'r')};
  const int published = PublishUntilReceived(*service, reject, inbox);
  ASSERT_GT(published, 0);
  if (!FirstSampleMayBeLost()) {
    EXPECT_EQ(published, 1);
  }
  EXPECT_EQ(inbox.messages()[0].reason, core::RejectReason::kBadScan);
  EXPECT_EQ(inbox.messages()[0].kind, core::SampleKind::kScan);
  EXPECT_EQ(inbox.messages()[0].message, reject.message);  // the full 256 characters
}

TEST_P(CyclonePubSub, AckReachesAMatchedSubscriber) {
  Inbox<core::Ack> inbox;
  auto service = Sender("service");
  auto robot = Receiver("robot");
  ASSERT_TRUE(service && robot);
  ASSERT_TRUE(robot->Subscribe(Topic::kAcks, inbox.Handler()).ok());
  ASSERT_TRUE(service->Advertise(Topic::kAcks).ok());
  ASSERT_TRUE(WaitForReaders(*service, Topic::kAcks, 1));
  const int published =
      PublishUntilReceived(*service, core::Ack{"floor-3", std::string(64, 'a'), 41, 40}, inbox);
  ASSERT_GT(published, 0);
  if (!FirstSampleMayBeLost()) {
    EXPECT_EQ(published, 1);
  }
  EXPECT_EQ(inbox.messages()[0].robot_id, std::string(64, 'a'));
  EXPECT_EQ(inbox.messages()[0].last_keyframe_id, 41u);
}

INSTANTIATE_TEST_SUITE_P(Vendors, CyclonePubSub, testing::PairsWithCyclone(), testing::PairName);

std::unique_ptr<CycloneDdsTransport> MakeCyclone(const std::string& name) {
  TransportOptions options;
  options.domain_id = kDomain;
  options.participant_name = name;
  options.require_loopback = true;
  auto transport = CycloneDdsTransport::Create(options);
  EXPECT_TRUE(transport.ok()) << transport.status().ToString();
  return transport.ok() ? std::move(*transport) : nullptr;
}

TEST(CycloneDdsTransport, OverBoundIdIsRefusedAndNeverArrives) {
  Inbox<core::Keyframe> inbox;
  auto robot = MakeCyclone("robot");
  auto service = MakeCyclone("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  core::Keyframe bad = messages::MakeKeyframe(1, 3);
  bad.robot_id = std::string(65, 'x');
  const Status refused = robot->Publish(bad);
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(refused.message(), "Keyframe.robot_id has 65 characters, the IDL allows at most 64");
  core::Keyframe too_many = messages::MakeKeyframe(1, 100001);
  EXPECT_THAT(robot->Publish(too_many).message(),
              HasSubstr("Keyframe.landmark_ids has 100001 elements"));
  // Reliable and ordered: once the good sample is in, the refused ones would have been before it.
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(2, 3)).ok());
  ASSERT_TRUE(inbox.WaitFor(1));
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].keyframe_id, 2u);
}

TEST(CycloneDdsTransport, ClientIdNamesTheVendorAndDiffersPerTransport) {
  auto first = MakeCyclone("first");
  auto second = MakeCyclone("second");
  ASSERT_TRUE(first && second);
  EXPECT_THAT(first->client_id(), ::testing::StartsWith("cyclonedds-"));
  EXPECT_EQ(first->client_id().size(), 11u + 32u);
  EXPECT_NE(first->client_id(), second->client_id());
}

TEST(CycloneDdsTransport, ReleasingAHistoryTwiceOrBeforeAnyWriteIsFine) {
  auto robot = MakeCyclone("robot");
  ASSERT_TRUE(robot);
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kScans).ok());  // no writer yet
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(1, 1)).ok());
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());
  EXPECT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());  // nothing written since
  EXPECT_TRUE(robot->Publish(messages::MakeKeyframe(2, 1)).ok());
}

TEST(CycloneDdsTransport, SecondSubscriptionToATopicIsRefused) {
  Inbox<core::Scan> inbox;
  auto transport = MakeCyclone("service");
  ASSERT_TRUE(transport);
  ASSERT_TRUE(transport->Subscribe(Topic::kScans, inbox.Handler()).ok());
  EXPECT_EQ(transport->Subscribe(Topic::kScans, inbox.Handler()).code(),
            ErrorCode::kFailedPrecondition);
}

// Unlike Fast DDS, nothing needs advertising beforehand: handlers run on the adapter's threads.
TEST(CycloneDdsTransport, HandlerMayStartPublishingOnANewTopic) {
  Inbox<core::Ack> acks;
  auto robot = MakeCyclone("robot");
  auto service = MakeCyclone("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(robot->Subscribe(Topic::kAcks, acks.Handler()).ok());
  ASSERT_TRUE(service
                  ->Subscribe(Topic::kKeyframes,
                              [&](TopicMessage message) {
                                const auto& keyframe = std::get<core::Keyframe>(message);
                                ASSERT_TRUE(service->Advertise(Topic::kAcks).ok());
                                ASSERT_TRUE(WaitForReaders(*service, Topic::kAcks, 1));
                                EXPECT_TRUE(
                                    service
                                        ->Publish(core::Ack{keyframe.map_id, keyframe.robot_id,
                                                            keyframe.keyframe_id, 1})
                                        .ok());
                              })
                  .ok());
  ASSERT_TRUE(robot->Publish(messages::MakeKeyframe(5, 1)).ok());
  ASSERT_TRUE(acks.WaitFor(1));
  EXPECT_EQ(acks.messages()[0].last_keyframe_id, 5u);
}

TEST(CycloneDdsTransport, NoHandlerRunsAfterTheTransportIsDestroyed) {
  std::atomic<int> calls{0};
  auto robot = MakeCyclone("robot");
  auto service = MakeCyclone("service");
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
}  // namespace placegraph::transport::cyclonedds
