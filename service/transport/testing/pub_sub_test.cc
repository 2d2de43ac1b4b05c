// Publish/subscribe conformance of both vendors' transports in one process over loopback UDP:
// every case runs each vendor with itself and across vendors (Fast DDS <-> Cyclone: @final types,
// XCDR1 both ways); the once-per-vendor cases are in one_vendor_test.cc. Cases share the binary's
// domains one after another; inboxes are declared before the transports because handlers write
// into them until those are gone.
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

class PubSub : public ::testing::TestWithParam<VendorPair> {
 protected:
  std::unique_ptr<DdsTransport> Sender(const std::string& name) {
    return MakeTransport(GetParam().sender, Domain(0), name);
  }
  std::unique_ptr<DdsTransport> Receiver(const std::string& name) {
    return MakeTransport(GetParam().receiver, Domain(0), name);
  }
  // A Cyclone VOLATILE reader takes samples of a writer of another vendor only once it has itself
  // matched that writer; the writer may match first and send before (Cyclone's
  // proxy_writer_add_connection starts such a reader "in sync"), so a sample written right after
  // WaitForReaders may be lost. The daemon re-sends acks every second; callers re-send requests
  // every 200 ms. The other way round the first sample can come a heartbeat (100 ms) late.
  bool FirstSampleMayBeLost() const {
    return GetParam().sender == Vendor::kFastDds && GetParam().receiver == Vendor::kCycloneDds;
  }
  // Publishes `message` every 400 ms until `inbox` holds one message (at most 6 s) and returns
  // how many publishes that took (0: none arrived).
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
    const core::Keyframe sent = MakeKeyframe(7, landmarks);
    ASSERT_TRUE(robot->Publish(sent).ok());
    ASSERT_TRUE(inbox.WaitFor(1, 8s));
    ExpectSameKeyframe(sent, inbox.messages().at(0));
  }
};

TEST_P(PubSub, KeyframeWithEveryFieldArrivesExactly) { ExpectKeyframeArrivesExactly(200); }

TEST_P(PubSub, LargestKeyframeTheIdlAllowsArrivesInFragments) {
  ExpectKeyframeArrivesExactly(100000);  // 4 MB, some 60 UDP datagrams
}

TEST_P(PubSub, DetectionsScansAndLoopClosuresArriveExactly) {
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
  scan.keyframe_id = 7;
  scan.stamp_ns = 123;
  scan.pose = core::Pose::Planar(4, 5, 0.25);
  scan.angle_min_rad = -1.5f;
  scan.angle_increment_rad = 0.0625f;
  scan.range_max_m = 12.f;
  scan.ranges_m = {1.f, 2.5f, 4.f};
  scan.qualities = {10.f, 20.f, 30.f};
  core::LoopClosure closure{"floor-3", "robot-a", 9, "robot-b", 2, core::Pose::Planar(1, 2, 3),
                            0.875f};
  ASSERT_TRUE(robot->Publish(set).ok());
  ASSERT_TRUE(robot->Publish(scan).ok());
  ASSERT_TRUE(robot->Publish(closure).ok());
  ASSERT_TRUE(detections.WaitFor(1, 8s) && scans.WaitFor(1) && closures.WaitFor(1));
  const core::DetectionSet got = detections.messages()[0];
  EXPECT_EQ(got.map_id, "floor-3");
  EXPECT_EQ(got.robot_id, "robot-a");
  EXPECT_EQ(got.keyframe_id, 7u);
  EXPECT_EQ(got.stamp_ns, 11);
  ASSERT_EQ(got.detections.size(), 2u);
  const core::Detection& d = got.detections[0];
  EXPECT_EQ(d.class_id, 12);
  EXPECT_EQ(d.confidence, 0.75f);
  EXPECT_EQ(d.bbox_cx, 0.5f);
  EXPECT_EQ(d.bbox_cy, 0.25f);
  EXPECT_EQ(d.bbox_w, 0.125f);
  EXPECT_EQ(d.bbox_h, 0.0625f);
  EXPECT_EQ(d.bearing_rad, -0.5f);
  EXPECT_EQ(got.detections[1].class_id, 79);
  const core::Scan got_scan = scans.messages()[0];
  EXPECT_EQ(got_scan.robot_id, "robot-a");
  EXPECT_EQ(got_scan.scan_id, 3u);
  EXPECT_EQ(got_scan.keyframe_id, 7u);
  EXPECT_EQ(got_scan.stamp_ns, 123);
  ExpectSamePose(got_scan.pose, scan.pose);
  EXPECT_EQ(got_scan.angle_min_rad, -1.5f);
  EXPECT_EQ(got_scan.angle_increment_rad, 0.0625f);
  EXPECT_EQ(got_scan.range_max_m, 12.f);
  EXPECT_EQ(got_scan.ranges_m, scan.ranges_m);
  EXPECT_EQ(got_scan.qualities, scan.qualities);
  const core::LoopClosure got_closure = closures.messages()[0];
  EXPECT_EQ(got_closure.map_id, "floor-3");
  EXPECT_EQ(got_closure.keyframe_id, 9u);
  EXPECT_EQ(got_closure.matched_robot_id, "robot-b");
  EXPECT_EQ(got_closure.matched_keyframe_id, 2u);
  ExpectSamePose(got_closure.relative_pose, closure.relative_pose);
  EXPECT_EQ(got_closure.score, 0.875f);
}

TEST_P(PubSub, EdgeStateReportsArriveExactlyWithTheirReason) {
  Inbox<core::EdgeStateReport> reports;
  auto robot = Sender("robot");
  auto service = Receiver("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kEdgeStates, reports.Handler()).ok());
  const core::EdgeStateReport blocked{"floor-3", "robot-a", (uint64_t{1} << 48) + 5, true,
                                      std::string(256, 'p'), -17};
  const core::EdgeStateReport open{"floor-3", "robot-a", 12, false, "", 99};
  ASSERT_TRUE(robot->Publish(blocked).ok());
  ASSERT_TRUE(robot->Publish(open).ok());
  ASSERT_TRUE(reports.WaitFor(2, 8s));
  EXPECT_EQ(reports.messages()[0], blocked) << "a reason of the full 256 bytes";
  EXPECT_EQ(reports.messages()[1], open);
  core::EdgeStateReport too_long = blocked;
  too_long.reason += "p";
  const Status refused = robot->Publish(too_long);
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(refused.message(), HasSubstr("EdgeStateReport.reason"));
}

TEST_P(PubSub, CategoryVectorArrivesExactly) {
  Inbox<core::CategoryVector> vectors;
  auto robot = Sender("robot");
  auto service = Receiver("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kCategoryVectors, vectors.Handler()).ok());
  const core::CategoryVector sent{"floor-3", "robot-a", 7, 11, {0.625f, 0.25f, 0.f, 0.125f}};
  ASSERT_TRUE(robot->Publish(sent).ok());
  ASSERT_TRUE(vectors.WaitFor(1, 8s));
  const core::CategoryVector got = vectors.messages()[0];
  EXPECT_EQ(got.map_id, "floor-3");
  EXPECT_EQ(got.robot_id, "robot-a");
  EXPECT_EQ(got.keyframe_id, 7u);
  EXPECT_EQ(got.stamp_ns, 11);
  EXPECT_EQ(got.probabilities, sent.probabilities);
}

TEST_P(PubSub, CategoryVectorBeyondTheIdlBoundIsNotSent) {
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  core::CategoryVector vector{"floor-3", "robot-a", 7, 11, std::vector<float>(65, 1.f / 65)};
  const Status s = robot->Publish(vector);
  EXPECT_EQ(s.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("CategoryVector.probabilities"));
}

// Cyclone serves late joiners from the durability_service history (KEEP_LAST 1 unless set):
// every sample must arrive, not only the last.
TEST_P(PubSub, LateSubscriberReceivesEveryIngestSampleAndMapEventPublishedBefore) {
  Inbox<core::Keyframe> keyframes;
  Inbox<core::MapEvent> events;
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  for (uint64_t id = 1; id <= 5; ++id) ASSERT_TRUE(robot->Publish(MakeKeyframe(id, 2)).ok());
  for (uint64_t seq = 1; seq <= 3; ++seq) {
    ASSERT_TRUE(robot
                    ->Publish(core::MapEvent{"floor-3", seq, core::EntityKind::kJunction, 8 + seq,
                                             core::EventKind::kMerged, 5,
                                             "junction merged " + std::to_string(seq)})
                    .ok());
  }
  auto late = Receiver("late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, keyframes.Handler()).ok());
  ASSERT_TRUE(late->Subscribe(Topic::kMapEvents, events.Handler()).ok());
  ASSERT_TRUE(keyframes.WaitFor(5, 8s)) << keyframes.size();
  ASSERT_TRUE(events.WaitFor(3)) << events.size();
  for (uint64_t i = 0; i < 5; ++i) EXPECT_EQ(keyframes.messages()[i].keyframe_id, i + 1);
  const core::MapEvent event = events.messages()[2];
  EXPECT_EQ(event.map_id, "floor-3");
  EXPECT_EQ(event.sequence_number, 3u);
  EXPECT_EQ(event.entity, core::EntityKind::kJunction);
  EXPECT_EQ(event.entity_id, 11u);
  EXPECT_EQ(event.kind, core::EventKind::kMerged);
  EXPECT_EQ(event.merged_into_id, 5u);
  EXPECT_EQ(event.detail, "junction merged 3");
}

TEST_P(PubSub, ReleasedHistoryIsNotReplayedToALateSubscriber) {
  Inbox<core::Keyframe> inbox;
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  ASSERT_TRUE(robot->Publish(MakeKeyframe(1, 1)).ok());
  ASSERT_TRUE(robot->ReleaseHistory(Topic::kKeyframes).ok());
  ASSERT_TRUE(robot->Publish(MakeKeyframe(2, 1)).ok());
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
TEST_P(PubSub, DeliveredHistoryIsReleasedAndUndeliveredHistoryKept) {
  auto robot = Sender("robot");
  ASSERT_TRUE(robot);
  Result<bool> unwritten = robot->ReleaseDeliveredHistory(Topic::kScans, 100ms);
  ASSERT_TRUE(unwritten.ok());
  EXPECT_FALSE(*unwritten) << "no writer yet";
  ASSERT_TRUE(robot->Publish(MakeKeyframe(1, 1)).ok());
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

  ASSERT_TRUE(robot->Publish(MakeKeyframe(2, 1)).ok());
  Inbox<core::Keyframe> late_inbox;
  auto late = Receiver("late");
  ASSERT_TRUE(late);
  ASSERT_TRUE(late->Subscribe(Topic::kKeyframes, late_inbox.Handler()).ok());
  ASSERT_TRUE(late_inbox.WaitFor(1, 8s));
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(late_inbox.size(), 1u) << "the delivered sample was released";
  EXPECT_EQ(late_inbox.messages()[0].keyframe_id, 2u);
}

TEST_P(PubSub, RejectReachesAMatchedSubscriberWithItsReason) {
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
  const core::Reject got = inbox.messages()[0];
  EXPECT_EQ(got.map_id, "floor-3");
  EXPECT_EQ(got.robot_id, "robot-a");
  EXPECT_EQ(got.kind, core::SampleKind::kScan);
  EXPECT_EQ(got.sample_id, 12u);
  EXPECT_EQ(got.reason, core::RejectReason::kBadScan);
  EXPECT_EQ(got.message, reject.message);  // the full 256 characters
}

TEST_P(PubSub, AckReachesAMatchedSubscriber) {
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
  EXPECT_EQ(inbox.messages()[0].map_id, "floor-3");
  EXPECT_EQ(inbox.messages()[0].robot_id, std::string(64, 'a'));
  EXPECT_EQ(inbox.messages()[0].last_keyframe_id, 41u);
  EXPECT_EQ(inbox.messages()[0].keyframes_stored, 40u);
}

TEST_P(PubSub, OverBoundSamplesAreRefusedAndNeverArrive) {
  Inbox<core::Keyframe> inbox;
  auto robot = Sender("robot");
  auto service = Receiver("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(service->Subscribe(Topic::kKeyframes, inbox.Handler()).ok());
  core::Keyframe bad = MakeKeyframe(1, 3);
  bad.robot_id = std::string(65, 'x');
  const Status refused = robot->Publish(bad);
  EXPECT_EQ(refused.code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(refused.message(), "Keyframe.robot_id has 65 characters, the IDL allows at most 64");
  EXPECT_THAT(robot->Publish(MakeKeyframe(1, 100001)).message(),
              HasSubstr("Keyframe.landmark_ids has 100001 elements"));
  // Reliable and ordered: once the good sample is in, the refused ones would have been before it.
  ASSERT_TRUE(robot->Publish(MakeKeyframe(2, 3)).ok());
  ASSERT_TRUE(inbox.WaitFor(1, 8s));
  std::this_thread::sleep_for(100ms);
  ASSERT_EQ(inbox.size(), 1u);
  EXPECT_EQ(inbox.messages()[0].keyframe_id, 2u);
}

TEST_P(PubSub, HandlerMayPublishOnAnAdvertisedTopic) {
  Inbox<core::Ack> acks;
  auto robot = Sender("robot");
  auto service = Receiver("service");
  ASSERT_TRUE(robot && service);
  ASSERT_TRUE(robot->Subscribe(Topic::kAcks, acks.Handler()).ok());
  ASSERT_TRUE(service->Advertise(Topic::kAcks).ok());
  ASSERT_TRUE(WaitForReaders(*service, Topic::kAcks, 1));
  ASSERT_TRUE(service
                  ->Subscribe(Topic::kKeyframes,
                              [&](TopicMessage message) {
                                const auto& keyframe = std::get<core::Keyframe>(message);
                                EXPECT_TRUE(service
                                                ->Publish(core::Ack{keyframe.map_id,
                                                                    keyframe.robot_id,
                                                                    keyframe.keyframe_id, 1})
                                                .ok());
                              })
                  .ok());
  // Each keyframe is acknowledged; a first ack may be lost across vendors (see above).
  for (uint64_t id = 5; id < 20 && !acks.WaitFor(1, 400ms); ++id) {
    ASSERT_TRUE(robot->Publish(MakeKeyframe(id, 1)).ok());
  }
  ASSERT_GE(acks.size(), 1u);
  EXPECT_GE(acks.messages()[0].last_keyframe_id, 5u);
}

INSTANTIATE_TEST_SUITE_P(Vendors, PubSub, EveryPair(), PairName);

}  // namespace
}  // namespace placegraph::transport::testing
