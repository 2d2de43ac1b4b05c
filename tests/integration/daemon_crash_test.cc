// kill -9 of placegraphd mid-ingest: no acknowledged keyframe is lost, and the robots' remaining
// samples arrive once it restarts (they wait in the robots' TRANSIENT_LOCAL writer history).
#include <sqlite3.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::testing {
namespace {

using namespace std::chrono_literals;

std::set<uint64_t> StoredIds(const std::string& db_path, const std::string& robot_id,
                             std::string* integrity) {
  std::set<uint64_t> ids;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return ids;
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr);
  if (sqlite3_step(stmt) == SQLITE_ROW) *integrity = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  sqlite3_finalize(stmt);
  sqlite3_prepare_v2(db, "SELECT keyframe_id FROM keyframes WHERE robot_id = ?", -1, &stmt, nullptr);
  sqlite3_bind_text(stmt, 1, robot_id.c_str(), -1, SQLITE_TRANSIENT);
  while (sqlite3_step(stmt) == SQLITE_ROW) ids.insert(static_cast<uint64_t>(sqlite3_column_int64(stmt, 0)));
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return ids;
}

TEST(DaemonCrash, KillNineLosesNoAcknowledgedKeyframeAndTheRestArrives) {
  const std::string dir = process::MakeTempDir("placegraph-crash");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start());
  ASSERT_EQ(daemon.Cli({"map", "create", "floor-1"}).exit_code, 0);

  constexpr int kRobots = 3;
  constexpr uint64_t kKeyframes = 400;
  std::vector<std::unique_ptr<Client>> robots;
  for (int r = 1; r <= kRobots; ++r) {
    ClientOptions options;
    options.domain_id = daemon.domain();
    options.require_loopback = true;
    auto client = Client::Create(options);
    ASSERT_TRUE(client.ok()) << client.status().ToString();
    robots.push_back(std::move(client).value());
  }

  std::atomic<bool> killed{false};
  std::vector<std::thread> publishers;
  for (int r = 0; r < kRobots; ++r) {
    publishers.emplace_back([&, r] {
      const std::string id = "robot-" + std::to_string(r + 1);
      for (uint64_t k = 1; k <= kKeyframes; ++k) {
        EXPECT_TRUE(robots[r]->PublishKeyframe(MakeKeyframe("floor-1", id, k)).ok());
        std::this_thread::sleep_for(2ms);
      }
    });
  }
  // Kill while the robots are mid-stream and some keyframes are acknowledged.
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (robots[0]->LastAcked("floor-1", "robot-1") < 50 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  daemon.Kill();
  killed = true;
  std::vector<uint64_t> acked_at_kill;
  for (int r = 0; r < kRobots; ++r) {
    acked_at_kill.push_back(robots[r]->LastAcked("floor-1", "robot-" + std::to_string(r + 1)));
  }
  ASSERT_GT(acked_at_kill[0], 0u) << "nothing was acknowledged before the kill";
  ASSERT_LT(acked_at_kill[0], kKeyframes) << "the kill came after the robots had finished";

  // Acknowledged means durable: they are in the file before anything restarts.
  for (int r = 0; r < kRobots; ++r) {
    std::string integrity;
    std::set<uint64_t> ids = StoredIds(daemon.db_path(), "robot-" + std::to_string(r + 1), &integrity);
    EXPECT_EQ(integrity, "ok");
    for (uint64_t k = 1; k <= acked_at_kill[r]; ++k) ASSERT_TRUE(ids.count(k)) << "acked " << k << " lost";
  }

  ASSERT_TRUE(daemon.Start());
  for (auto& t : publishers) t.join();
  for (int r = 0; r < kRobots; ++r) {
    ASSERT_TRUE(robots[r]->WaitForAcks(60s).ok()) << daemon.Log();
  }
  for (int r = 0; r < kRobots; ++r) {
    const std::string id = "robot-" + std::to_string(r + 1);
    auto listed = daemon.CliJson({"keyframes", "--map", "floor-1", "--robot", id, "--tail", "4096"});
    ASSERT_TRUE(listed);
    std::multiset<uint64_t> ids;
    for (const JsonValue& k : (*listed)["keyframes"].array()) ids.insert(static_cast<uint64_t>(k["keyframe_id"].number()));
    EXPECT_EQ(ids.size(), kKeyframes) << id;
    for (uint64_t k = 1; k <= kKeyframes; ++k) EXPECT_EQ(ids.count(k), 1u) << id << " " << k;
  }
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
