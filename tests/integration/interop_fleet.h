// A real placegraphd on one DDS vendor with robots, the CLI and late subscribers on either: the
// checks every interop_*_test.cc case runs, whichever vendors it puts where.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_INTEROP_FLEET_H_
#define PLACEGRAPH_TESTS_INTEGRATION_INTEROP_FLEET_H_

#include <chrono>
#include <condition_variable>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::testing {

using transport::Vendor;

inline std::string VendorFlag(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds";
}

// One robot: its client (one DDS participant) and the robot id it publishes as.
struct InteropRobot {
  std::unique_ptr<Client> client;
  std::string id;
};


class InteropFleet : public ::testing::Test {
 protected:
  static constexpr const char* kMap = "floor-1";

  // Starts placegraphd on `daemon`, points the CLI at `cli` and creates kMap through the CLI.
  void StartDaemon(Vendor daemon, Vendor cli) {
    dir_ = process::MakeTempDir("placegraph-interop");
    daemon_ = std::make_unique<DaemonProcess>(dir_, process::TestDomain(),
                                              std::vector<std::string>{"--dds", VendorFlag(daemon)});
    daemon_->SetCliVendor(VendorFlag(cli));
    ASSERT_TRUE(daemon_->Start());
    process::RunResult created = daemon_->Cli({"map", "create", kMap});
    ASSERT_EQ(created.exit_code, 0) << created.err;
  }

  void TearDown() override {
    robots_.clear();
    daemon_.reset();
    if (!HasFailure()) process::RemoveTree(dir_);
  }

  static std::unique_ptr<Client> MakeClient(Vendor vendor, int domain, const std::string& name) {
    ClientOptions options;
    options.vendor = vendor;
    options.domain_id = domain;
    options.require_loopback = true;
    options.participant_name = name;
    auto client = Client::Create(options);
    EXPECT_TRUE(client.ok()) << client.status().ToString();
    return client.ok() ? std::move(client).value() : nullptr;
  }

  // Adds a robot publishing as `id` through a client of `vendor`.
  InteropRobot& AddRobot(Vendor vendor, const std::string& id) {
    robots_.push_back({MakeClient(vendor, daemon_->domain(), id), id});
    EXPECT_NE(robots_.back().client, nullptr) << id;
    return robots_.back();
  }

  // Every robot publishes keyframes 1..count at once, every fourth twice (a re-sent sample), and
  // waits for its acknowledgements. Then the CLI must show each keyframe stored exactly once.
  void ExpectEveryKeyframeStoredOnceAndAcknowledged(int count) {
    std::vector<std::thread> threads;
    for (InteropRobot& robot : robots_) {
      threads.emplace_back([&robot, count] {
        for (uint64_t k = 1; k <= static_cast<uint64_t>(count); ++k) {
          EXPECT_TRUE(robot.client->PublishKeyframe(MakeKeyframe(kMap, robot.id, k)).ok());
          if (k % 4 == 0) {
            EXPECT_TRUE(robot.client->PublishKeyframe(MakeKeyframe(kMap, robot.id, k)).ok());
          }
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
    for (InteropRobot& robot : robots_) {
      const Status acked = robot.client->WaitForAcks(std::chrono::seconds(15));
      ASSERT_TRUE(acked.ok()) << robot.id << ": " << acked.ToString();
      EXPECT_EQ(robot.client->LastAcked(kMap, robot.id), static_cast<uint64_t>(count));
    }
    for (const InteropRobot& robot : robots_) ExpectStoredOnce(robot.id, count);
  }

  // `placegraph keyframes` lists ids 1..count for `robot_id`, each once, and status agrees.
  void ExpectStoredOnce(const std::string& robot_id, int count) {
    auto listed = daemon_->CliJson({"keyframes", "--map", kMap, "--robot", robot_id, "--tail", "4096"});
    ASSERT_TRUE(listed);
    std::multiset<uint64_t> ids;
    for (const JsonValue& k : (*listed)["keyframes"].array()) {
      ids.insert(static_cast<uint64_t>(k["keyframe_id"].number()));
    }
    ASSERT_EQ(ids.size(), static_cast<size_t>(count)) << robot_id;
    for (uint64_t k = 1; k <= static_cast<uint64_t>(count); ++k) {
      EXPECT_EQ(ids.count(k), 1u) << robot_id << " keyframe " << k;
    }
    auto status = daemon_->CliJson({"status", "--map", kMap});
    ASSERT_TRUE(status);
    bool found = false;
    for (const JsonValue& r : (*status)["robots"].array()) {
      if (r["robot_id"].string() != robot_id || r["map_id"].string() != kMap) continue;
      found = true;
      EXPECT_EQ(r["keyframes_stored"].number(), count) << robot_id;
      EXPECT_EQ(r["last_keyframe_id"].number(), count) << robot_id;
    }
    EXPECT_TRUE(found) << robot_id << " missing from placegraph status";
  }

  // A keyframe with a NaN pose and one for an unknown map: both come back to the robot as rejects
  // with their reasons, which lets WaitForAcks return. Across vendors a participant can miss the
  // other's first discovery heartbeat and match its endpoints a second or more later (README,
  // "Cyclone DDS and interoperability"); a reject (VOLATILE, sent once) published before that is
  // lost, so the pair is sent again, with new ids, until a reject came back (at most 10 times).
  void ExpectRejectsReach(InteropRobot& robot, uint64_t next_id) {
    std::multiset<std::string> reasons;
    for (int attempt = 0; attempt < 10 && reasons.empty(); ++attempt) {
      core::Keyframe nan_pose = MakeKeyframe(kMap, robot.id, next_id + attempt);
      nan_pose.pose.translation.x() = std::numeric_limits<double>::quiet_NaN();
      ASSERT_TRUE(robot.client->PublishKeyframe(nan_pose).ok());
      ASSERT_TRUE(
          robot.client->PublishKeyframe(MakeKeyframe("no-such-floor", robot.id, 1 + attempt)).ok());
      const Status settled = robot.client->WaitForAcks(std::chrono::seconds(1));
      if (!settled.ok() && attempt == 9) {
        ADD_FAILURE() << robot.id << ": " << settled.ToString() << "\nthe daemon says: "
                      << daemon_->Cli({"status", "--json"}).out;
      }
      for (const core::Reject& reject : robot.client->Rejects()) {
        if (reject.robot_id != robot.id) continue;
        reasons.insert(std::string(core::RejectReasonName(reject.reason)));
        EXPECT_FALSE(reject.message.empty());
      }
    }
    EXPECT_EQ(std::set<std::string>(reasons.begin(), reasons.end()),
              (std::set<std::string>{"non_finite_pose", "unknown_map"}))
        << robot.id;
  }

  // The CLI creates a second map (the daemon publishes a map event) and lists both; a robot's
  // own client gets a status reply over its vendor.
  void ExpectQueriesAnswer(InteropRobot& robot) {
    process::RunResult created = daemon_->Cli({"map", "create", "floor-2"});
    ASSERT_EQ(created.exit_code, 0) << created.err;
    auto maps = daemon_->CliJson({"maps"});
    ASSERT_TRUE(maps);
    std::set<std::string> ids;
    for (const JsonValue& m : (*maps)["maps"].array()) ids.insert(m["map_id"].string());
    EXPECT_EQ(ids, (std::set<std::string>{kMap, "floor-2"}));
    Result<core::MapQueryReply> status = robot.client->GetStatus();
    ASSERT_TRUE(status.ok()) << status.status().ToString();
    EXPECT_GE(status->robots.size(), robots_.size());
  }

  // A subscriber on `vendor` that joins now receives the creation events of both maps, which
  // were published before it existed (map_events is TRANSIENT_LOCAL).
  void ExpectLateSubscriberGetsMapEvents(Vendor vendor) {
    std::mutex mutex;
    std::condition_variable arrived;
    std::set<std::string> created;
    auto late = MakeClient(vendor, daemon_->domain(), "late-subscriber");
    ASSERT_NE(late, nullptr);
    ASSERT_TRUE(late->OnMapEvent([&](const core::MapEvent& event) {
                      if (event.entity != core::EntityKind::kMap ||
                          event.kind != core::EventKind::kCreated) {
                        return;
                      }
                      std::lock_guard<std::mutex> lock(mutex);
                      created.insert(event.map_id);
                      arrived.notify_all();
                    }).ok());
    std::unique_lock<std::mutex> lock(mutex);
    EXPECT_TRUE(arrived.wait_for(lock, std::chrono::seconds(10), [&] { return created.size() >= 2; }));
    EXPECT_EQ(created, (std::set<std::string>{kMap, "floor-2"}));
    lock.unlock();
    late.reset();
  }

  void ExpectCleanStop() { EXPECT_EQ(daemon_->Stop(), 0) << daemon_->Log(); }

  std::string dir_;
  std::unique_ptr<DaemonProcess> daemon_;
  std::deque<InteropRobot> robots_;  // a deque: AddRobot's references stay valid
};

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_INTEROP_FLEET_H_
