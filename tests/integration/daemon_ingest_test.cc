// placegraphd end to end: real daemon process, real DDS robots, the real CLI, a real SQLite file.
#include <sqlite3.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "service/transport/transport_interface.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::testing {
namespace {

using namespace std::chrono_literals;

std::unique_ptr<Client> MakeRobotClient(int domain, const std::string& name) {
  ClientOptions options;
  options.domain_id = domain;
  options.require_loopback = true;
  options.participant_name = name;
  auto client = Client::Create(options);
  EXPECT_TRUE(client.ok()) << client.status().ToString();
  return client.ok() ? std::move(client).value() : nullptr;
}

// Reads the file the way an operator would after a shutdown: integrity and row counts.
struct DatabaseCheck {
  std::string integrity;
  int64_t keyframes = -1;
};
DatabaseCheck CheckDatabase(const std::string& path) {
  DatabaseCheck check;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return check;
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr);
  if (sqlite3_step(stmt) == SQLITE_ROW) {
    check.integrity = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  }
  sqlite3_finalize(stmt);
  sqlite3_prepare_v2(db, "SELECT count(*) FROM keyframes", -1, &stmt, nullptr);
  if (sqlite3_step(stmt) == SQLITE_ROW) check.keyframes = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return check;
}

// The status rows of one map, by robot id (a robot's rejects for other maps have rows too).
std::map<std::string, const JsonValue*> RobotsById(const JsonValue& status,
                                                   const std::string& map_id = "floor-1") {
  std::map<std::string, const JsonValue*> robots;
  for (const JsonValue& r : status["robots"].array()) {
    if (r["map_id"].string() == map_id) robots[r["robot_id"].string()] = &r;
  }
  return robots;
}

class DaemonIngestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = process::MakeTempDir("placegraph-ingest");
    daemon_ = std::make_unique<DaemonProcess>(dir_, process::TestDomain());
    ASSERT_TRUE(daemon_->Start());
    process::RunResult created = daemon_->Cli({"map", "create", "floor-1"});
    ASSERT_EQ(created.exit_code, 0) << created.err;
  }
  void TearDown() override {
    daemon_.reset();
    if (!HasFailure()) process::RemoveTree(dir_);
  }
  std::string dir_;
  std::unique_ptr<DaemonProcess> daemon_;
};

TEST_F(DaemonIngestTest, ThreeRobotsHaveEveryKeyframeStoredExactlyOnce) {
  constexpr int kRobots = 3, kKeyframes = 40;
  std::vector<std::unique_ptr<Client>> robots;
  for (int r = 1; r <= kRobots; ++r) {
    robots.push_back(MakeRobotClient(daemon_->domain(), "robot-" + std::to_string(r)));
    ASSERT_NE(robots.back(), nullptr);
  }
  std::vector<std::thread> threads;
  for (int r = 0; r < kRobots; ++r) {
    threads.emplace_back([&, r] {
      const std::string id = "robot-" + std::to_string(r + 1);
      for (uint64_t k = 1; k <= kKeyframes; ++k) {
        EXPECT_TRUE(robots[r]->PublishKeyframe(MakeKeyframe("floor-1", id, k)).ok());
        // A robot that re-sends (it restarted, or its SLAM re-emitted) must not be stored twice.
        if (k % 4 == 0) {
          EXPECT_TRUE(robots[r]->PublishKeyframe(MakeKeyframe("floor-1", id, k)).ok());
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  for (auto& robot : robots) ASSERT_TRUE(robot->WaitForAcks(30s).ok());

  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  auto by_id = RobotsById(*status);
  for (int r = 1; r <= kRobots; ++r) {
    const std::string id = "robot-" + std::to_string(r);
    ASSERT_TRUE(by_id.count(id)) << id;
    EXPECT_EQ((*by_id[id])["keyframes_stored"].number(), kKeyframes) << id;
    EXPECT_EQ((*by_id[id])["last_keyframe_id"].number(), kKeyframes) << id;
    EXPECT_EQ(robots[r - 1]->LastAcked("floor-1", id), static_cast<uint64_t>(kKeyframes));

    auto listed = daemon_->CliJson({"keyframes", "--map", "floor-1", "--robot", id, "--tail", "1000"});
    ASSERT_TRUE(listed);
    std::multiset<uint64_t> ids;
    for (const JsonValue& k : (*listed)["keyframes"].array()) {
      ids.insert(static_cast<uint64_t>(k["keyframe_id"].number()));
    }
    ASSERT_EQ(ids.size(), static_cast<size_t>(kKeyframes)) << id;
    for (uint64_t k = 1; k <= kKeyframes; ++k) EXPECT_EQ(ids.count(k), 1u) << id << " " << k;
  }

  EXPECT_EQ(daemon_->Stop(), 0) << daemon_->Log();
  DatabaseCheck check = CheckDatabase(daemon_->db_path());
  EXPECT_EQ(check.integrity, "ok");
  EXPECT_EQ(check.keyframes, kRobots * kKeyframes);
}

// A restarted service is a late-joining reader of the robots' TRANSIENT_LOCAL history: once
// acknowledged (keyframes) or delivered (what came with them), samples leave that history, so a
// restart is not sent the robot's whole past and a robot's memory does not grow with it.
TEST_F(DaemonIngestTest, SettledSamplesAreNotSentAgainToALateJoiningReader) {
  std::unique_ptr<Client> robot = MakeRobotClient(daemon_->domain(), "robot-1");
  ASSERT_NE(robot, nullptr);
  constexpr uint64_t kKeyframes = 300;  // more than the client's release batch (256)
  for (uint64_t k = 1; k <= kKeyframes; ++k) {
    ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", "robot-1", k, 20)).ok());
    ASSERT_TRUE(robot->PublishScan(MakeScan("floor-1", "robot-1", k)).ok());
    ASSERT_TRUE(robot->PublishDetections(MakeDetections("floor-1", "robot-1", k)).ok());
  }
  ASSERT_TRUE(robot->WaitForAcks(30s).ok());
  EXPECT_EQ(robot->LastAcked("floor-1", "robot-1"), kKeyframes);
  // WaitForAcks drops the delivered history too when DDS delivers within 200 ms; on a loaded
  // machine it may not yet, and a robot that must know calls WaitForDelivery.
  ASSERT_TRUE(robot->WaitForDelivery(30s).ok());

  transport::TransportOptions options;
  options.domain_id = daemon_->domain();
  options.require_loopback = true;
  options.participant_name = "late-reader";
  auto late = transport::CreateTransport(transport::Vendor::kFastDds, options);
  ASSERT_TRUE(late.ok()) << late.status().ToString();
  std::atomic<int> keyframes{0}, scans{0}, detections{0};
  ASSERT_TRUE((*late)->Subscribe(transport::Topic::kKeyframes, [&](transport::TopicMessage) { ++keyframes; }).ok());
  ASSERT_TRUE((*late)->Subscribe(transport::Topic::kScans, [&](transport::TopicMessage) { ++scans; }).ok());
  ASSERT_TRUE((*late)->Subscribe(transport::Topic::kDetections, [&](transport::TopicMessage) { ++detections; }).ok());
  // Samples published now, unacknowledged yet, are what a late reader must still receive.
  ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", "robot-1", kKeyframes + 1, 20)).ok());
  ASSERT_TRUE(robot->PublishScan(MakeScan("floor-1", "robot-1", kKeyframes + 1)).ok());
  ASSERT_TRUE(robot->PublishDetections(MakeDetections("floor-1", "robot-1", kKeyframes + 1)).ok());
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while ((keyframes.load() < 1 || scans.load() < 1 || detections.load() < 1) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  std::this_thread::sleep_for(1500ms);  // what history still held would have arrived by now
  EXPECT_EQ(keyframes.load(), 1) << "the late reader got the new keyframe and none of the 300 acknowledged";
  EXPECT_EQ(scans.load(), 1) << "the late reader got the new scan and none of the 300 delivered";
  EXPECT_EQ(detections.load(), 1) << "the late reader got the new detections and none of the 300 delivered";
  EXPECT_TRUE(robot->WaitForAcks(30s).ok());
}

TEST_F(DaemonIngestTest, EveryBadSampleGetsARejectWithItsReasonAndStoresNothing) {
  auto robot = MakeRobotClient(daemon_->domain(), "bad-robot");
  ASSERT_NE(robot, nullptr);
  const std::string id = "robot-bad";
  ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", id, 10)).ok());
  ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", id, 20)).ok());
  ASSERT_TRUE(robot->WaitForAcks(20s).ok());

  struct Case {
    std::string reason;
    core::Keyframe keyframe;
  };
  std::vector<Case> cases;
  {
    core::Keyframe k = MakeKeyframe("floor-1", id, 21);
    k.pose.translation.x() = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"non_finite_pose", k});
  }
  {
    core::Keyframe k = MakeKeyframe("floor-1", id, 22);
    k.pose.rotation = Eigen::Quaterniond(1.01, 0, 0, 0);
    cases.push_back({"bad_quaternion", k});
  }
  {
    // Finite, but far beyond any building: the segmenter's grid could not hold it.
    core::Keyframe k = MakeKeyframe("floor-1", id, 26);
    k.pose.translation.y() = 3e12;
    cases.push_back({"pose_out_of_range", k});
  }
  cases.push_back({"unknown_map", MakeKeyframe("no-such-floor", id, 23)});
  cases.push_back({"bad_map_id", MakeKeyframe("", id, 24)});
  cases.push_back({"keyframe_id_regression", MakeKeyframe("floor-1", id, 15)});
  {
    core::Keyframe k = MakeKeyframe("floor-1", id, 25);
    k.descriptors.assign(7, 0);
    cases.push_back({"bad_descriptors", k});
  }
  for (const Case& c : cases) ASSERT_TRUE(robot->PublishKeyframe(c.keyframe).ok()) << c.reason;

  core::DetectionSet bad_class;
  bad_class.map_id = "floor-1";
  bad_class.robot_id = id;
  bad_class.keyframe_id = 20;
  bad_class.detections.resize(1);
  bad_class.detections[0].class_id = 80;
  bad_class.detections[0].confidence = 0.5f;
  ASSERT_TRUE(robot->PublishDetections(bad_class).ok());
  core::DetectionSet bad_confidence = bad_class;
  bad_confidence.detections[0].class_id = 3;
  bad_confidence.detections[0].confidence = 1.5f;
  ASSERT_TRUE(robot->PublishDetections(bad_confidence).ok());

  // An empty robot id comes from another robot process (its own settled-keyframe bookkeeping).
  ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", "", 1)).ok());

  // A repeat of a committed id is acknowledged again, never a reject nor a second row.
  ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("floor-1", id, 10)).ok());

  const std::multiset<std::string> expected = {
      "non_finite_pose", "bad_quaternion", "unknown_map",    "bad_map_id",   "keyframe_id_regression",
      "bad_descriptors", "bad_class_id",   "bad_confidence", "bad_robot_id", "pose_out_of_range"};
  std::multiset<std::string> got;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (got.size() < expected.size() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
    got.clear();
    for (const core::Reject& r : robot->Rejects()) {
      got.insert(std::string(core::RejectReasonName(r.reason)));
      EXPECT_FALSE(r.message.empty());
    }
  }
  EXPECT_EQ(got, expected);

  auto status = daemon_->CliJson({"status"});
  ASSERT_TRUE(status);
  std::multiset<std::string> counted;
  for (const JsonValue& c : (*status)["reject_counts"].array()) {
    for (int i = 0; i < static_cast<int>(c["count"].number()); ++i) counted.insert(c["reason"].string());
  }
  EXPECT_EQ(counted, expected);
  auto by_id = RobotsById(*status);
  ASSERT_TRUE(by_id.count(id));
  EXPECT_EQ((*by_id[id])["keyframes_stored"].number(), 2);
  EXPECT_EQ((*by_id[id])["last_keyframe_id"].number(), 20);

  EXPECT_EQ(daemon_->Stop(), 0) << daemon_->Log();
  DatabaseCheck check = CheckDatabase(daemon_->db_path());
  EXPECT_EQ(check.integrity, "ok");
  EXPECT_EQ(check.keyframes, 2);
}

TEST(DaemonAutoCreate, UnknownMapIsCreatedWithAutoCreateMaps) {
  const std::string dir = process::MakeTempDir("placegraph-autocreate");
  {
    DaemonProcess daemon(dir, process::TestDomain(1), {"--auto-create-maps"});
    ASSERT_TRUE(daemon.Start());
    auto robot = MakeRobotClient(daemon.domain(), "auto-robot");
    ASSERT_NE(robot, nullptr);
    ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("new-floor", "robot-a", 1)).ok());
    ASSERT_TRUE(robot->WaitForAcks(20s).ok());
    auto maps = daemon.CliJson({"maps"});
    ASSERT_TRUE(maps);
    ASSERT_EQ((*maps)["maps"].size(), 1u);
    EXPECT_EQ((*maps)["maps"][0]["map_id"].string(), "new-floor");
    EXPECT_EQ((*maps)["maps"][0]["keyframes"].number(), 1);
    EXPECT_EQ(daemon.Stop(), 0);
  }
  process::RemoveTree(dir);
}

TEST(DaemonLongRun, RenderReadsEveryKeyframeOfARobotWithMoreThanOneListReplyHolds) {
  // 4500 keyframes: more than the 4096 one LIST_KEYFRAMES reply carries, so the reader pages.
  // (Places page the same way: LIST_PLACES from an id on.)
  constexpr uint64_t kKeyframes = 4500;
  const std::string dir = process::MakeTempDir("placegraph-longrun");
  {
    DaemonProcess daemon(dir, process::TestDomain(2), {"--auto-create-maps"});
    ASSERT_TRUE(daemon.Start());
    auto robot = MakeRobotClient(daemon.domain(), "long-robot");
    ASSERT_NE(robot, nullptr);
    for (uint64_t id = 1; id <= kKeyframes; ++id) {
      // One corridor walked up and down: the same walls in view, so a few places, not thousands.
      core::Keyframe k = MakeKeyframe("long-floor", "robot-a", id, 0);
      k.pose = core::Pose::Planar(0.01 * static_cast<double>(id % 500), 1.0, 0.0);
      for (uint64_t l = 1; l <= 40; ++l) k.landmark_ids.push_back(l);
      ASSERT_TRUE(robot->PublishKeyframe(k).ok());
    }
    ASSERT_TRUE(robot->WaitForAcks(60s).ok());
    const std::string png = dir + "/long.png";
    auto rendered = daemon.CliJson({"render", "--map", "long-floor", "--png", png});
    ASSERT_TRUE(rendered);
    EXPECT_EQ((*rendered)["keyframes"].number(), static_cast<double>(kKeyframes));
    EXPECT_TRUE(std::filesystem::exists(png));

    // Keyframes that share few landmarks each start a place: more places than one reply holds.
    for (uint64_t id = 1; id <= 4200; ++id) {
      ASSERT_TRUE(robot->PublishKeyframe(MakeKeyframe("many-places", "robot-a", id, 20)).ok());
    }
    ASSERT_TRUE(robot->WaitForAcks(60s).ok());
    size_t listed = 0;
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (listed <= 4096 && std::chrono::steady_clock::now() < deadline) {
      auto places = daemon.CliJson({"places", "--map", "many-places", "--all"});
      ASSERT_TRUE(places);
      listed = (*places)["places"].size();
      if (listed <= 4096) std::this_thread::sleep_for(200ms);
    }
    EXPECT_GT(listed, 4096u) << "places are listed page by page";
    EXPECT_EQ(daemon.Stop(), 0);
  }
  process::RemoveTree(dir);
}

TEST(DaemonConfig, PlacegraphConfigPrintsWhatTheDaemonRunsWith) {
  const std::string dir = process::MakeTempDir("placegraph-config");
  {
    const std::string conf = dir + "/placegraphd.conf";
    std::ofstream(conf) << "segmenter.st360.change.th = 0.45\nmax-batch-delay-ms = 7\n";
    // A flag wins over the config file.
    const std::vector<std::string> extra = {"--config", conf, "--max-batch-delay-ms", "9"};
    DaemonProcess daemon(dir, process::TestDomain(3), extra);
    ASSERT_TRUE(daemon.Start());
    process::RunResult config = daemon.Cli({"config"});
    ASSERT_EQ(config.exit_code, 0) << config.err;
    EXPECT_NE(config.out.find("segmenter.st360.change.th = 0.45"), std::string::npos) << config.out;
    EXPECT_NE(config.out.find("max-batch-delay-ms = 9"), std::string::npos) << config.out;
    // What the daemon says over DDS is what --print-config says for the same command line.
    std::vector<std::string> argv = {process::BinaryPath("service/daemon/placegraphd"), "--db",
                                     daemon.db_path(), "--domain",
                                     std::to_string(daemon.domain()), "--loopback-only"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    argv.push_back("--print-config");
    process::RunResult printed = process::Run(argv, dir + "/print-config");
    ASSERT_EQ(printed.exit_code, 0) << printed.err;
    EXPECT_EQ(config.out, printed.out);
    auto json = daemon.CliJson({"config"});
    ASSERT_TRUE(json);
    EXPECT_GT((*json)["options"].size(), 50u);
    EXPECT_EQ((*json)["options"][0]["key"].string(), "db");
    EXPECT_EQ((*json)["options"][0]["value"].string(), daemon.db_path());
    EXPECT_EQ(daemon.Stop(), 0);
  }
  process::RemoveTree(dir);
}

TEST(Cli, ExitsWithCode2WhenNoDaemonAnswers) {
  const std::string dir = process::MakeTempDir("placegraph-nodaemon");
  process::RunResult r = placegraph::process::Run({process::BinaryPath("client/cli/placegraph"), "status", "--domain",
                     std::to_string(process::TestDomain(2)), "--timeout", "700"},
                    dir + "/cli");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no placegraphd answered"), std::string::npos) << r.err;
  process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
