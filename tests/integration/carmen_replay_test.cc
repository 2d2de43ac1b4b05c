// placegraph-replay-carmen against a real placegraphd: a piece of a real CARMEN log (intel, from
// ../shared; skipped when it is absent) and a constructed log with bad lines, as a user runs them.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "client/process/child_process.h"
#include "tests/integration/settled_listing.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

std::optional<std::filesystem::path> SharedLog(const std::string& name) {
  std::filesystem::path shared;
  if (const char* dir = std::getenv("PLACEGRAPH_SHARED_DIR")) {
    shared = dir;
  } else {
    shared = std::filesystem::path(process::SourcePath("")) / ".." / "shared";
  }
  const std::filesystem::path log = shared / "data" / "laser_logs" / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(log, ec)) return std::nullopt;
  return log;
}

std::optional<JsonValue> LastJsonLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return JsonValue::Parse(text.substr(text.find_last_of('\n') + 1));
}

process::RunResult Replay(const DaemonProcess& daemon, const std::string& dir, std::vector<std::string> args) {
  std::vector<std::string> argv = {process::BinaryPath("client/replay/placegraph-replay-carmen"), "--domain",
                                   std::to_string(daemon.domain()), "--ack-timeout-s", "60", "--json"};
  argv.insert(argv.end(), args.begin(), args.end());
  return process::Run(argv, dir + "/replay", std::chrono::seconds(90));
}

TEST(CarmenReplay, APieceOfTheIntelLogIsStoredAndAcknowledged) {
  const auto log = SharedLog("intel-corrected.log.gz");
  if (!log) GTEST_SKIP() << "../shared/data/laser_logs/intel-corrected.log.gz is absent";
  const std::string dir = process::MakeTempDir("placegraph-carmen-replay");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start());
  ASSERT_EQ(daemon.Cli({"map", "create", "intel"}).exit_code, 0);

  const process::RunResult replay = Replay(daemon, dir, {log->string(), "--map", "intel", "--robot", "intel-1",
                                                         "--max-scans", "300"});
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("300 FLASER scans of 180 beams from -90.00 deg by 1.000 deg"), std::string::npos)
      << replay.out;
  const auto counts = LastJsonLine(replay.out);
  ASSERT_TRUE(counts) << replay.out;
  EXPECT_EQ((*counts)["scans"].number(), 300);
  EXPECT_EQ((*counts)["bad_lines"].number(), 0);
  EXPECT_EQ((*counts)["rejected"].number(), 0);
  const double keyframes = (*counts)["keyframes"].number();
  EXPECT_GT(keyframes, 100);  // the robot drove: about one keyframe per 0.5 m
  EXPECT_EQ((*counts)["last_acked"].number(), keyframes);

  const auto status = daemon.CliJson({"status"});
  ASSERT_TRUE(status);
  ASSERT_EQ((*status)["robots"].size(), 1u);
  EXPECT_EQ((*status)["robots"][0]["robot_id"].string(), "intel-1");
  EXPECT_EQ((*status)["robots"][0]["keyframes_stored"].number(), keyframes);
  EXPECT_EQ((*status)["rejects_total"].number(), 0);

  // The first 300 scans drive once round the lab's ring corridor: its corners come out as junctions
  // (measured: 8 junctions, 5 of them L, with the shipped model of 623f8f4). The junction layer
  // works after the acknowledgement, so the test waits until the listing has settled.
  std::optional<JsonValue> junctions = SettledListing(daemon, {"junctions", "--map", "intel", "--json"});
  ASSERT_TRUE(junctions) << daemon.Log();
  ASSERT_GE((*junctions)["junctions"].size(), 3u) << "no junctions from a lap of the intel ring corridor";
  size_t corners = 0;
  for (const JsonValue& j : (*junctions)["junctions"].array()) corners += j["type"].string() == "L" ? 1 : 0;
  EXPECT_GE(corners, 2u) << "the ring's corners are L junctions";
  EXPECT_GE((*junctions)["edges"].size(), 1u) << "corridor edges link the junctions the robot passed";
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

TEST(CarmenReplay, BadLinesAreNamedAndSkippedAndTheRestIsReplayed) {
  const std::string dir = process::MakeTempDir("placegraph-carmen-bad-lines");
  const std::string path = dir + "/bad.log";  // plain text: the tool reads gzip'd and plain logs
  std::string text = "PARAM robot_front_laser_max 50 0 nohost 0\n";
  for (int i = 0; i < 6; ++i) {
    text += "FLASER 3 1.0 2.0 60.0 " + std::to_string(0.6 * i) + " 0 0 0 0 0 " + std::to_string(i) + " pippo 0\n";
    if (i == 2) text += "FLASER 3 1.0 nan 1.0 0 0 0 0 0 0 1 pippo 1\n";  // line 5
  }
  std::ofstream(path) << text;

  DaemonProcess daemon(dir, process::TestDomain(1));
  ASSERT_TRUE(daemon.Start());
  const process::RunResult replay = Replay(daemon, dir, {path, "--map", "made-up", "--create-map"});
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.err.find("bad.log:5: FLASER: beam 1 reads 'nan'"), std::string::npos) << replay.err;
  const auto counts = LastJsonLine(replay.out);
  ASSERT_TRUE(counts) << replay.out;
  EXPECT_EQ((*counts)["bad_lines"].number(), 1);
  EXPECT_EQ((*counts)["scans"].number(), 6);
  EXPECT_EQ((*counts)["keyframes"].number(), 6);  // 0.6 m apart: each scan a keyframe
  EXPECT_EQ((*counts)["no_return_beams"].number(), 6);  // 60 m is beyond the log's 50 m
  EXPECT_EQ((*counts)["last_acked"].number(), 6);

  const process::RunResult missing = Replay(daemon, dir, {dir + "/absent.log.gz", "--map", "made-up"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
  const process::RunResult usage = Replay(daemon, dir, {path});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("--map is required"), std::string::npos) << usage.err;
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
