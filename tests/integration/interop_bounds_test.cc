// Samples that break the IDL's bounds, sent by raw peers of both vendors (placegraph-overbound-peer)
// to a real placegraphd on either vendor: the daemon must neither crash nor stall, must store only
// the valid keyframe that follows them, and must keep serving robots and the CLI.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/interop_fleet.h"

namespace placegraph::testing {
namespace {

constexpr uint64_t kValidKeyframeId = 10;  // what placegraph-overbound-peer writes last

// Runs the peer on `vendor` as robot `robot_id`; it exits 0 once the daemon acknowledged (at the
// DDS level) every bad sample and the valid keyframe after them.
void RunOverboundPeer(Vendor vendor, int domain, const std::string& robot_id,
                      const std::string& dir) {
  process::RunResult peer = process::Run({process::BinaryPath("service/transport/testing/placegraph-overbound-peer"),
                        "--dds", VendorFlag(vendor), "--domain", std::to_string(domain), "--map",
                        "floor-1", "--robot", robot_id},
                       dir + "/peer-" + robot_id, std::chrono::seconds(40));
  EXPECT_EQ(peer.exit_code, 0) << robot_id << ": " << peer.err;
}

// The reject reasons the daemon counted for `robot_id`.
std::multiset<std::string> RejectReasons(const JsonValue& status, const std::string& robot_id) {
  std::multiset<std::string> reasons;
  for (const JsonValue& c : status["reject_counts"].array()) {
    if (c["robot_id"].string() != robot_id) continue;
    for (int i = 0; i < static_cast<int>(c["count"].number()); ++i) {
      reasons.insert(c["reason"].string());
    }
  }
  return reasons;
}

class InteropBounds : public InteropFleet {
 protected:
  // Both peers send their bad samples, then the daemon is checked as a user would.
  void ExpectDaemonSurvivesBothPeers(Vendor robots) {
    RunOverboundPeer(Vendor::kCycloneDds, daemon_->domain(), "cyclone-peer", dir_);
    RunOverboundPeer(Vendor::kFastDds, daemon_->domain(), "fastdds-peer", dir_);
    for (const char* peer : {"cyclone-peer", "fastdds-peer"}) {
      auto listed = daemon_->CliJson({"keyframes", "--map", kMap, "--robot", peer});
      ASSERT_TRUE(listed);
      ASSERT_EQ((*listed)["keyframes"].size(), 1u) << peer;
      EXPECT_EQ((*listed)["keyframes"][0]["keyframe_id"].number(), kValidKeyframeId) << peer;
    }
    // Still serving ingest on both vendors and queries afterwards.
    AddRobot(robots, "robot-after");
    AddRobot(robots == Vendor::kFastDds ? Vendor::kCycloneDds : Vendor::kFastDds, "robot-after-2");
    ExpectEveryKeyframeStoredOnceAndAcknowledged(5);
    ExpectQueriesAnswer(robots_.front());
  }
};

TEST_F(InteropBounds, FastDdsDaemonRejectsOrDropsOverBoundSamplesAndKeepsServing) {
  StartDaemon(Vendor::kFastDds, Vendor::kFastDds);
  ExpectDaemonSurvivesBothPeers(Vendor::kCycloneDds);
  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  // Fast DDS reads sequences of any length (even the 12 MB keyframe, three times its type's
  // maximum size) and the adapter reads ids from the CDR bytes, never cut: the daemon's own
  // validation refuses what is too long, the 107-byte map id included, and the wrong enum.
  EXPECT_EQ(RejectReasons(*status, "cyclone-peer"),
            (std::multiset<std::string>{"bad_map_id", "too_many_landmarks", "too_many_landmarks",
                                        "too_many_detections"}));
  EXPECT_EQ(RejectReasons(*status, "fastdds-peer"),
            (std::multiset<std::string>{"too_many_landmarks", "bad_tracking", "bad_scan"}));
  EXPECT_EQ((*status)["undecodable_total"].number(), 0);
  ExpectCleanStop();
}

TEST_F(InteropBounds, CycloneDaemonDropsOverBoundSamplesAndKeepsServing) {
  StartDaemon(Vendor::kCycloneDds, Vendor::kCycloneDds);
  ExpectDaemonSurvivesBothPeers(Vendor::kFastDds);
  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  // Cyclone checks every bound (and enum) while deserializing and drops the sample (acknowledging
  // it, so the writer does not stall): the daemon counts each as undecodable from Cyclone's log.
  // Every one came before its writer's first decodable sample, so no robot is named and nothing
  // is rejected: 3 keyframes and a detection set of cyclone-peer, 2 keyframes and a scan of
  // fastdds-peer (the over-long request's client id is no robot's sample).
  EXPECT_TRUE(RejectReasons(*status, "cyclone-peer").empty());
  EXPECT_TRUE(RejectReasons(*status, "fastdds-peer").empty());
  EXPECT_EQ((*status)["undecodable_total"].number(), 7) << daemon_->Log();
  ExpectCleanStop();
}

}  // namespace
}  // namespace placegraph::testing
