// The bad-input corpus: every class of sample placegraphd must refuse, sent to the real daemon on
// each vendor by real DDS peers (placegraph::Client for what the IDL can carry, placegraph-raw-peer
// for raw CDR bytes), next to good robots. The daemon must name each refusal's reason (status, by
// robot and reason: exactly the expected counts, nothing else refused), store none of it (read
// from the SQLite file after a clean stop), count what it could not decode per writer, and store
// everything the good robots sent.
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::testing {
namespace {

using transport::Vendor;
using Counts = std::map<std::pair<std::string, std::string>, int>;  // (robot id, reason) -> count

constexpr const char* kMap = "floor-1";
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
const std::string kLongRobot(64, 'A');  // a good robot; its id plus one byte must not become it

std::string VendorFlag(Vendor vendor) { return vendor == Vendor::kFastDds ? "fastdds" : "cyclonedds"; }

// Rows of the file, as an operator would read them after the daemon stopped.
std::vector<std::string> Rows(const std::string& path, const std::string& sql) {
  std::vector<std::string> rows;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return rows;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK) {
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        if (c > 0) row += "|";
        const unsigned char* text = sqlite3_column_text(stmt, c);
        row += text ? std::string(reinterpret_cast<const char*>(text), sqlite3_column_bytes(stmt, c))
                    : "NULL";
      }
      rows.push_back(row);
    }
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

Counts RejectCounts(const JsonValue& status) {
  Counts counts;
  for (const JsonValue& c : status["reject_counts"].array()) {
    counts[{c["robot_id"].string(), c["reason"].string()}] += static_cast<int>(c["count"].number());
  }
  return counts;
}

std::string Describe(const Counts& counts) {
  std::string text;
  for (const auto& [key, n] : counts) text += "  " + key.first + " " + key.second + " x" + std::to_string(n) + "\n";
  return text;
}

core::Scan GoodScan(const std::string& robot, uint64_t scan_id, uint64_t keyframe_id) {
  core::Scan s;
  s.map_id = kMap;
  s.robot_id = robot;
  s.scan_id = scan_id;
  s.keyframe_id = keyframe_id;
  s.pose = PoseOf(keyframe_id);
  s.angle_min_rad = -1.5f;
  s.angle_increment_rad = 0.05f;
  s.range_max_m = 12.f;
  s.ranges_m.assign(60, 3.f);
  s.qualities.assign(60, 40.f);
  return s;
}

core::LoopClosure Loop(const std::string& robot, uint64_t keyframe_id, const std::string& matched,
                       uint64_t matched_id) {
  core::LoopClosure l;
  l.map_id = kMap;
  l.robot_id = robot;
  l.keyframe_id = keyframe_id;
  l.matched_robot_id = matched;
  l.matched_keyframe_id = matched_id;
  l.score = 0.8f;
  return l;
}

class BadInputCorpus : public ::testing::TestWithParam<Vendor> {
 protected:
  void SetUp() override {
    dir_ = process::MakeTempDir("placegraph-corpus");
    // A short keyframe wait, so the robot that never sends keyframes is refused within the test.
    daemon_ = std::make_unique<DaemonProcess>(
        dir_, process::TestDomain(),
        std::vector<std::string>{"--dds", VendorFlag(GetParam()), "--keyframe-wait-ms", "2000"});
    daemon_->SetCliVendor(VendorFlag(GetParam()));
    ASSERT_TRUE(daemon_->Start());
    ASSERT_EQ(daemon_->Cli({"map", "create", kMap}).exit_code, 0);
  }
  void TearDown() override {
    clients_.clear();
    daemon_.reset();
    if (!HasFailure()) process::RemoveTree(dir_);
  }

  Client& NewClient(const std::string& name) {
    ClientOptions options;
    options.vendor = GetParam();
    options.domain_id = daemon_->domain();
    options.require_loopback = true;
    options.participant_name = name;
    auto client = Client::Create(options);
    EXPECT_TRUE(client.ok()) << client.status().ToString();
    clients_.push_back(std::move(client).value());
    return *clients_.back();
  }

  void Publish(Client& client, const transport::TopicMessage& message) {
    const Status s = std::visit(
        [&](const auto& m) -> Status {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, core::Keyframe>) return client.PublishKeyframe(m);
          if constexpr (std::is_same_v<T, core::DetectionSet>) return client.PublishDetections(m);
          if constexpr (std::is_same_v<T, core::Scan>) return client.PublishScan(m);
          if constexpr (std::is_same_v<T, core::LoopClosure>) return client.PublishLoopClosure(m);
          return InvalidArgument("not a robot topic");
        },
        message);
    ASSERT_TRUE(s.ok()) << s.ToString();
  }

  // Polls `placegraph status` until the daemon counted `total` rejects (or 20 s went by).
  JsonValue StatusOnceRejected(uint64_t total) {
    std::optional<JsonValue> status;
    for (int i = 0; i < 100; ++i) {
      status = daemon_->CliJson({"status"});
      if (status && (*status)["rejects_total"].number() >= static_cast<double>(total)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    EXPECT_TRUE(status);
    return status ? *status : JsonValue();
  }

  std::string dir_;
  std::unique_ptr<DaemonProcess> daemon_;
  std::vector<std::unique_ptr<Client>> clients_;
};

TEST_P(BadInputCorpus, EveryRefusalHasItsReasonNothingOfItIsStoredAndGoodRobotsAreUnaffected) {
  const bool fastdds = GetParam() == Vendor::kFastDds;
  Client& good = NewClient("good");
  Client& hostile = NewClient("hostile");
  Client& scratch = NewClient("scratch");  // bad ids: their rejects cannot settle a robot

  // Good robots: 5 keyframes with detections and a scan each, a loop closure; and robot A x 64.
  for (uint64_t k = 1; k <= 5; ++k) {
    Publish(good, MakeKeyframe(kMap, "good", k));
    Publish(good, MakeDetections(kMap, "good", k));
    Publish(good, GoodScan("good", k, k));
  }
  Publish(good, Loop("good", 5, "good", 1));
  for (uint64_t k = 1; k <= 3; ++k) Publish(good, MakeKeyframe(kMap, kLongRobot, k));

  // What the IDL can carry but must be refused, from robot "hostile" (which also sends keyframes 1
  // and 4, and detections for keyframe 1, all good).
  Counts expected;
  // Keyframes with a bad id go through `scratch`: their rejects name the escaped id, so they
  // never settle the robot a client waits for.
  const auto refuse = [&](const std::string& robot, const char* reason, transport::TopicMessage m) {
    const auto* k = std::get_if<core::Keyframe>(&m);
    const bool bad_id = k != nullptr && (k->robot_id != "hostile" || k->map_id != kMap);
    Publish(bad_id ? scratch : hostile, m);
    ++expected[{robot, reason}];
  };
  core::Keyframe kf = MakeKeyframe(kMap, "hostile", uint64_t{1} << 63);
  refuse("hostile", "bad_keyframe_id", kf);  // stored as a negative integer before
  kf.keyframe_id = 0;
  refuse("hostile", "bad_keyframe_id", kf);
  Publish(hostile, MakeKeyframe(kMap, "hostile", 1));
  for (int variant = 0; variant < 5; ++variant) {
    core::Scan s = GoodScan("hostile", 10 + variant, 1);
    if (variant == 0) s.angle_increment_rad = 0.f;
    if (variant == 1) s.angle_increment_rad = -0.05f;
    if (variant == 2) s.qualities[7] = kNan;
    if (variant == 3) s.ranges_m.clear(), s.qualities.clear();
    if (variant == 4) s.angle_increment_rad = 0.2f;  // 60 beams over 11.8 rad: more than a turn
    refuse("hostile", "bad_scan", s);
  }
  core::Scan far_scan = GoodScan("hostile", 16, uint64_t{1} << 63);
  refuse("hostile", "bad_keyframe_id", far_scan);
  core::DetectionSet far_detections = MakeDetections(kMap, "hostile", ~uint64_t{0});
  refuse("hostile", "bad_keyframe_id", far_detections);
  refuse("hostile", "bad_robot_id", Loop("hostile", 1, "r\x1b]0;owned\x07", 1));
  refuse("hostile", "unknown_keyframe", GoodScan("hostile", 20, 3));  // keyframe 3 never comes
  refuse("hostile", "unknown_keyframe", Loop("hostile", 1, "ghost", 1));
  refuse("hostile", "bad_loop_closure", Loop("hostile", 1, "hostile", 1));
  refuse("hostile", "unknown_keyframe", Loop("hostile", 1, "good", 999));
  for (int variant = 0; variant < 3; ++variant) {
    core::DetectionSet d = MakeDetections(kMap, "hostile", 1);
    if (variant == 0) d.detections[0].bbox_cx = kNan;
    if (variant == 1) d.detections[0].bbox_w = -0.2f;
    if (variant == 2) d.detections[0].bearing_rad = std::numeric_limits<float>::infinity();
    refuse("hostile", "bad_detection", d);
  }
  core::DetectionSet first = MakeDetections(kMap, "hostile", 1);
  Publish(hostile, first);
  core::DetectionSet second = first;
  second.detections[0].confidence = 0.3f;
  refuse("hostile", "duplicate_detections", second);
  Publish(hostile, first);  // the same set again: a replay, ignored
  Publish(hostile, MakeKeyframe(kMap, "hostile", 4));
  refuse("silent", "unknown_keyframe", MakeDetections(kMap, "silent", 1));  // no keyframes, ever
  // Ids: counted under their escaped form, distinct ones apart.
  refuse("r\\x1b[31mred", "bad_robot_id", MakeKeyframe(kMap, "r\x1b[31mred", 1));
  refuse("r\\x0afake", "bad_robot_id", MakeKeyframe(kMap, "r\nfake", 1));
  refuse("r\\xff", "bad_robot_id", MakeKeyframe(kMap, "r\xff", 1));
  refuse("r\\xfe", "bad_robot_id", MakeKeyframe(kMap, "r\xfe", 1));
  refuse("hostile", "bad_map_id", MakeKeyframe("floor-1\x1b", "hostile", 9));

  // Raw CDR from placegraph-raw-peer as robot "raw-peer" (see raw_peer_main.cc): keyframes 1 and
  // 7 are good. Fast DDS hands the adapter the bytes, so the 65-byte id and the wrong enum get
  // their own reasons; Cyclone refuses both while decoding, before any id is visible, so they are
  // undecodable there, refused to the robot their writer announced with keyframe 1.
  process::RunResult raw = process::Run(
      {process::BinaryPath("service/transport/testing/placegraph-raw-peer"), "--domain",
       std::to_string(daemon_->domain()), "--map", kMap, "--robot", "raw-peer", "--cut-robot", kLongRobot},
      dir_ + "/raw-peer", std::chrono::seconds(40));
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  ++expected[{"raw-peer", "bad_map_id"}];          // keyframe 3: "floor-1\0evil"
  expected[{"raw-peer", "undecodable"}] += 2;      // keyframes 4 (no NUL) and 6 (empty string)
  if (fastdds) {
    ++expected[{std::string(61, 'A') + "...", "bad_robot_id"}];  // keyframe 2, never cut
    ++expected[{"raw-peer", "bad_tracking"}];                     // keyframe 5
  } else {
    expected[{"raw-peer", "undecodable"}] += 2;
  }

  ASSERT_TRUE(good.WaitForAcks(std::chrono::seconds(15)).ok());
  ASSERT_TRUE(hostile.WaitForAcks(std::chrono::seconds(15)).ok());
  uint64_t total = 0;
  for (const auto& [key, n] : expected) total += n;
  JsonValue status = StatusOnceRejected(total);
  const Counts counted = RejectCounts(status);
  EXPECT_EQ(counted, expected) << "counted:\n" << Describe(counted) << "expected:\n" << Describe(expected);

  // Undecodable samples per writer: the raw keyframe writer (named raw-peer) and the detections
  // writer that never sent a decodable sample (named no robot).
  std::multiset<std::pair<std::string, int>> undecodable;
  for (const JsonValue& u : status["undecodable"].array()) {
    undecodable.insert({u["kind"].string() + ":" + u["robot_id"].string(), static_cast<int>(u["count"].number())});
  }
  const std::multiset<std::pair<std::string, int>> expected_undecodable = {
      {"keyframe:raw-peer", fastdds ? 2 : 4}, {"detections:", 1}};
  EXPECT_EQ(undecodable, expected_undecodable);

  // The good robots got every ack and no reject; their robots' status is what they sent.
  EXPECT_EQ(good.LastAcked(kMap, "good"), 5u);
  EXPECT_EQ(good.LastAcked(kMap, kLongRobot), 3u);

  ASSERT_EQ(daemon_->Stop(), 0) << daemon_->Log();
  const std::string db = daemon_->db_path();
  EXPECT_EQ(Rows(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  std::vector<std::string> keyframes = {"good|1|1", "good|2|1", "good|3|1", "good|4|1", "good|5|1",
                                        "hostile|1|1", "hostile|4|0", "raw-peer|1|0", "raw-peer|7|0"};
  for (int k = 1; k <= 3; ++k) keyframes.push_back(kLongRobot + "|" + std::to_string(k) + "|0");
  std::sort(keyframes.begin(), keyframes.end());
  EXPECT_EQ(Rows(db, "SELECT robot_id, keyframe_id, detection_count FROM keyframes ORDER BY 1, 2"),
            keyframes);
  EXPECT_EQ(Rows(db, "SELECT map_id FROM maps"), std::vector<std::string>{kMap});
  EXPECT_EQ(Rows(db, "SELECT robot_id, scan_id, keyframe_id FROM scans ORDER BY 1, 2"),
            (std::vector<std::string>{"good|1|1", "good|2|2", "good|3|3", "good|4|4", "good|5|5"}));
  EXPECT_EQ(Rows(db, "SELECT robot_id, keyframe_id, matched_robot_id, matched_keyframe_id FROM loop_closures"),
            std::vector<std::string>{"good|5|good|1"});
  // The first detection set of hostile's keyframe 1 stands (confidence 0.9, not 0.3).
  EXPECT_EQ(Rows(db, "SELECT hex(detections) FROM keyframes WHERE robot_id = 'hostile' AND keyframe_id = 1"),
            Rows(db, "SELECT hex(detections) FROM keyframes WHERE robot_id = 'good' AND keyframe_id = 1"));
}

INSTANTIATE_TEST_SUITE_P(BothVendors, BadInputCorpus,
                         ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return info.param == Vendor::kFastDds ? "FastDds" : "CycloneDds"; });

}  // namespace
}  // namespace placegraph::testing
